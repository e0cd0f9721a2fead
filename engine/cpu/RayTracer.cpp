#include "cpu/RayTracer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace svogi::cpu {

namespace {

constexpr float kPi = 3.14159265358979f;

bool rayBox(const glm::vec3& o, const glm::vec3& invD, const glm::vec3& mn, const glm::vec3& mx, float tMax) {
    const glm::vec3 t0 = (mn - o) * invD, t1 = (mx - o) * invD;
    const glm::vec3 lo = glm::min(t0, t1), hi = glm::max(t0, t1);
    const float enter = std::max(std::max(lo.x, lo.y), std::max(lo.z, 0.0f));
    const float exit = std::min(std::min(hi.x, hi.y), std::min(hi.z, tMax));
    return enter <= exit;
}

// Möller-Trumbore; both faces.
bool rayTriangle(const glm::vec3& o, const glm::vec3& d, const glm::vec3& a, const glm::vec3& b,
                 const glm::vec3& c, float tMax, float& t, float& u, float& v) {
    const glm::vec3 e1 = b - a, e2 = c - a;
    const glm::vec3 p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f) return false;
    const float inv = 1.0f / det;
    const glm::vec3 s = o - a;
    u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) return false;
    const glm::vec3 q = glm::cross(s, e1);
    v = glm::dot(d, q) * inv;
    if (v < 0.0f || u + v > 1.0f) return false;
    t = glm::dot(e2, q) * inv;
    return t > 0.0f && t < tMax;
}

struct Rng {  // PCG32
    std::uint64_t state;
    explicit Rng(std::uint64_t seed) : state(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
    float next() {
        const std::uint64_t old = state;
        state = old * 6364136223846793005ULL + 1442695040888963407ULL;
        const std::uint32_t x = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        const std::uint32_t rot = static_cast<std::uint32_t>(old >> 59u);
        const std::uint32_t r = (x >> rot) | (x << ((32u - rot) & 31u));
        return static_cast<float>(r >> 8) * (1.0f / 16777216.0f);
    }
};

template <class F>
void parallelRows(int height, F&& f) {
    const unsigned n = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < n; ++t)
        threads.emplace_back([&, t] {
            for (int y = static_cast<int>(t); y < height; y += static_cast<int>(n)) f(y);
        });
    for (auto& th : threads) th.join();
}

// Runs `radiance(x, y)` for every pixel, rows in parallel, into an RGBA image (alpha 1).
template <typename F>
ImageF renderPixels(int width, int height, F&& radiance) {
    ImageF img{width, height, std::vector<float>(static_cast<size_t>(width) * height * 4, 0.0f)};
    parallelRows(height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            const glm::vec3 L = radiance(x, y);
            float* p = img.at(x, y);
            p[0] = L.x;
            p[1] = L.y;
            p[2] = L.z;
            p[3] = 1.0f;
        }
    });
    return img;
}

}  // namespace

RayTracer::RayTracer(const scene::Scene& s) : scene_(s) {
    const std::uint32_t tris = static_cast<std::uint32_t>(s.triangleCount());
    order_.resize(tris);
    std::iota(order_.begin(), order_.end(), 0u);
    centroids_.resize(tris);
    for (std::uint32_t t = 0; t < tris; ++t)
        centroids_[t] = (s.vertices[s.indices[3 * t]].position + s.vertices[s.indices[3 * t + 1]].position +
                         s.vertices[s.indices[3 * t + 2]].position) /
                        3.0f;
    nodes_.reserve(2 * tris / 2 + 1);
    nodes_.push_back({});
    build(0, 0, tris, 0);
}

void RayTracer::build(std::uint32_t node, std::uint32_t first, std::uint32_t count, int depth) {
    glm::vec3 mn(1e30f), mx(-1e30f), cmn(1e30f), cmx(-1e30f);
    for (std::uint32_t i = first; i < first + count; ++i) {
        const std::uint32_t t = order_[i];
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& p =
                scene_.vertices[scene_.indices[3 * t + static_cast<std::uint32_t>(k)]].position;
            mn = glm::min(mn, p);
            mx = glm::max(mx, p);
        }
        cmn = glm::min(cmn, centroids_[t]);
        cmx = glm::max(cmx, centroids_[t]);
    }
    nodes_[node].min = mn;
    nodes_[node].max = mx;
    if (count <= 4 || depth > 40) {
        nodes_[node].left = first;
        nodes_[node].count = count;
        return;
    }
    const glm::vec3 ext = cmx - cmn;
    const int axis = ext.x > ext.y && ext.x > ext.z ? 0 : (ext.y > ext.z ? 1 : 2);
    const std::uint32_t mid = first + count / 2;
    std::nth_element(
        order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
        [&](std::uint32_t a, std::uint32_t b) { return centroids_[a][axis] < centroids_[b][axis]; });
    const std::uint32_t left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[node].left = left;
    nodes_[node].count = 0;
    build(left, first, mid - first, depth + 1);
    build(left + 1, mid, first + count - mid, depth + 1);
}

template <bool AnyHit>
bool RayTracer::traverse(const glm::vec3& o, const glm::vec3& d, float tMax, Hit* hit) const {
    const glm::vec3 invD =
        1.0f / glm::vec3(d.x == 0.0f ? 1e-30f : d.x, d.y == 0.0f ? 1e-30f : d.y, d.z == 0.0f ? 1e-30f : d.z);
    std::uint32_t stack[96];
    int sp = 0;
    stack[sp++] = 0;
    bool found = false;
    float best = tMax;
    while (sp > 0) {
        const Node& n = nodes_[stack[--sp]];
        if (!rayBox(o, invD, n.min, n.max, best)) continue;
        if (n.count > 0) {
            for (std::uint32_t i = n.left; i < n.left + n.count; ++i) {
                const std::uint32_t t = order_[i];
                float tt, u, v;
                const auto& V = scene_.vertices;
                const auto& I = scene_.indices;
                if (rayTriangle(o, d, V[I[3 * t]].position, V[I[3 * t + 1]].position,
                                V[I[3 * t + 2]].position, best, tt, u, v)) {
                    if (AnyHit) return true;
                    best = tt;
                    found = true;
                    *hit = Hit{tt, t, u, v};
                }
            }
        } else {
            stack[sp++] = n.left;
            stack[sp++] = n.left + 1;
        }
    }
    return found;
}

bool RayTracer::closestHit(const glm::vec3& o, const glm::vec3& d, float tMax, Hit& hit) const {
    return traverse<false>(o, d, tMax, &hit);
}

bool RayTracer::occluded(const glm::vec3& o, const glm::vec3& d, float tMax) const {
    return traverse<true>(o, d, tMax, nullptr);
}

RayTracer::Surface RayTracer::surface(const Hit& h, const glm::vec3& rayDir) const {
    const auto& V = scene_.vertices;
    const auto& I = scene_.indices;
    const scene::Vertex &a = V[I[3 * h.triangle]], &b = V[I[3 * h.triangle + 1]],
                        &c = V[I[3 * h.triangle + 2]];
    Surface s;
    const float w = 1.0f - h.u - h.v;
    s.position = w * a.position + h.u * b.position + h.v * c.position;
    glm::vec3 n = glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
    if (glm::dot(n, rayDir) > 0.0f) n = -n;
    s.normal = n;
    const scene::Material& m = scene_.materials[a.material];
    glm::vec3 albedo = glm::vec3(m.baseColorFactor);
    if (m.baseColor.image >= 0) {  // nearest texel, enough for the reference scenes' flat materials
        const scene::Image& img = scene_.images[static_cast<size_t>(m.baseColor.image)];
        const glm::vec2 uv = w * a.uv + h.u * b.uv + h.v * c.uv;
        const int x = static_cast<int>(std::floor((uv.x - std::floor(uv.x)) * img.width)) % img.width;
        const int y = static_cast<int>(std::floor((uv.y - std::floor(uv.y)) * img.height)) % img.height;
        const std::uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
        auto lin = [](std::uint8_t v) {
            const float c = v / 255.0f;
            return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
        };
        albedo *= glm::vec3(lin(p[0]), lin(p[1]), lin(p[2]));
    }
    s.albedo = albedo;
    s.emission = m.emissiveFactor * m.emissiveStrength;
    return s;
}

glm::vec3 RayTracer::directDiffuse(const Surface& s) const {
    glm::vec3 e(0.0f);
    const float eps = 1e-4f * std::max(1.0f, glm::length(scene_.bounds.size()));
    const glm::vec3 origin = s.position + s.normal * eps;
    for (const auto& l : scene_.lights) {
        if (l.type == scene::LightType::Directional) {
            const glm::vec3 toL = -glm::normalize(l.direction);
            const float c = glm::dot(s.normal, toL);
            if (c > 0.0f && !occluded(origin, toL, 1e30f)) e += l.color * l.intensity * c;
        } else {
            glm::vec3 d = l.position - s.position;
            const float dist = glm::length(d);
            d /= dist;
            const float c = glm::dot(s.normal, d);
            if (c <= 0.0f || occluded(origin, d, dist - eps)) continue;
            float att = 1.0f / (dist * dist);
            if (l.range > 0.0f) {
                const float q = dist / l.range;
                att *= std::pow(std::clamp(1.0f - q * q * q * q, 0.0f, 1.0f), 2.0f);
            }
            if (l.type == scene::LightType::Spot) {
                const float cosOuter = std::cos(l.outerConeAngle), cosInner = std::cos(l.innerConeAngle);
                const float k = std::clamp((glm::dot(glm::normalize(l.direction), -d) - cosOuter) /
                                               std::max(0.001f, cosInner - cosOuter),
                                           0.0f, 1.0f);
                att *= k * k;
            }
            e += l.color * l.intensity * att * c;
        }
    }
    return s.emission + s.albedo / kPi * e;
}

ReferenceCamera ReferenceCamera::from(const scene::Camera& c, int width, int height) {
    ReferenceCamera r;
    r.position = c.position;
    r.forward = glm::normalize(c.forward());
    r.up = glm::normalize(c.up());
    r.right = glm::normalize(glm::cross(r.forward, r.up));
    r.tanHalfFov = std::tan(0.5f * c.yfov);
    r.aspect = static_cast<float>(width) / static_cast<float>(height);
    return r;
}

glm::vec3 ReferenceCamera::rayThroughPixelCentre(int x, int y, int width, int height) const {
    const float sx = (2.0f * (x + 0.5f) / width - 1.0f) * tanHalfFov * aspect;
    const float sy = (1.0f - 2.0f * (y + 0.5f) / height) * tanHalfFov;
    return glm::normalize(forward + sx * right + sy * up);
}

ImageF renderDirectDiffuse(const RayTracer& rt, const ReferenceCamera& cam, int width, int height) {
    return renderPixels(width, height, [&](int x, int y) {
        const glm::vec3 d = cam.rayThroughPixelCentre(x, y, width, height);
        Hit h;
        glm::vec3 L(0.0f);
        if (rt.closestHit(cam.position, d, 1e30f, h)) L = rt.directDiffuse(rt.surface(h, d));
        return L;
    });
}

namespace {

// Picks surface points in proportion to area times an estimate of the radiance they send towards the image's
// surfaces, so that the reference sees small sunlit patches and emitters without millions of hemisphere
// samples. Each triangle is split into k x k x 2 sub-triangles on a barycentric grid (k from its longest
// edge); a sub-triangle's density is the largest direct-diffuse radiance at its corners and centre, on the
// sides that face some of `receivers` (surface points the camera sees), plus a floor of kFloor times the
// unshadowed bound so that every point that could send light keeps a non-zero density: the estimate stays
// unbiased whatever the heuristic misses, it only decides the variance. Without the shadowed radiance, a
// sunlit patch on a large floor triangle got a few per cent of the samples and the sunlit roof outside the
// room most.
struct SurfaceSampler {
    static constexpr float kFloor = 0.002f;
    static constexpr int kMaxSplit = 32;
    struct Tri {
        std::uint32_t first = 0;  // first sub-triangle
        int k = 1;
        float subArea = 0.0f;
    };
    std::vector<Tri> tris;
    std::vector<double> cdf;     // over all sub-triangles: area x density
    std::vector<float> density;  // per sub-triangle
    double total = 0.0;

    static int subIndex(int k, float u, float v) {
        const float fu = u * k, fv = v * k;
        const int i = std::clamp(static_cast<int>(fu), 0, k - 1);
        const int j = std::clamp(static_cast<int>(fv), 0, k - 1 - i);
        const bool upper = (fu - i) + (fv - j) > 1.0f && i + j < k - 1;
        return (i * k + j) * 2 + (upper ? 1 : 0);
    }
    // Barycentric corners (u, v) of sub-triangle `sub` of a k-split triangle.
    static void subCorners(int k, int sub, glm::vec2 c[3]) {
        const int cell = sub / 2, i = cell / k, j = cell % k;
        const float s = 1.0f / static_cast<float>(k);
        if (sub % 2 == 0) {
            c[0] = {i * s, j * s}, c[1] = {(i + 1) * s, j * s}, c[2] = {i * s, (j + 1) * s};
        } else {
            c[0] = {(i + 1) * s, j * s}, c[1] = {(i + 1) * s, (j + 1) * s}, c[2] = {i * s, (j + 1) * s};
        }
    }

    SurfaceSampler(const RayTracer& rt, const std::vector<glm::vec3>& receivers) {
        const scene::Scene& s = rt.scene();
        const std::size_t n = s.triangleCount();
        const float cell = 0.02f * std::max(1e-6f, glm::length(s.bounds.size()));
        tris.resize(n);
        std::vector<float> bounds(n);
        std::vector<glm::vec3> normals(n);
        std::vector<std::uint8_t> sides(n);  // bit 0: the front faces a receiver, bit 1: the back
        std::uint32_t subs = 0;
        for (std::size_t t = 0; t < n; ++t) {
            const auto& a = s.vertices[s.indices[3 * t]];
            const glm::vec3 pa = a.position, pb = s.vertices[s.indices[3 * t + 1]].position,
                            pc = s.vertices[s.indices[3 * t + 2]].position;
            const glm::vec3 c = glm::cross(pb - pa, pc - pa);
            const float area = 0.5f * glm::length(c);
            const glm::vec3 nrm = area > 0.0f ? glm::normalize(c) : glm::vec3(0.0f);
            const scene::Material& m = s.materials[a.material];
            const glm::vec3 e = m.emissiveFactor * m.emissiveStrength;
            glm::vec3 irr(0.0f);
            for (const auto& l : s.lights)
                if (l.type == scene::LightType::Directional)
                    irr += l.color * l.intensity * std::abs(glm::dot(nrm, glm::normalize(l.direction)));
            const glm::vec3 lmax = e + glm::vec3(m.baseColorFactor) / kPi * irr;
            bounds[t] = std::max({lmax.x, lmax.y, lmax.z});
            normals[t] = nrm;
            const float longest =
                std::max({glm::length(pb - pa), glm::length(pc - pb), glm::length(pa - pc)});
            Tri& tri = tris[t];
            tri.first = subs;
            tri.k =
                bounds[t] > 0.0f ? std::clamp(static_cast<int>(std::ceil(longest / cell)), 1, kMaxSplit) : 1;
            tri.subArea = area / static_cast<float>(tri.k * tri.k);
            subs += static_cast<std::uint32_t>(2 * tri.k * tri.k);
            for (const auto& r : receivers) {
                const float h = glm::dot(r - pa, nrm);
                sides[t] |= (h > 0.0f ? 1 : 0) | (h < 0.0f ? 2 : 0);
            }
        }
        // The shadowed radiance of every sub-triangle, triangles in parallel (the same values in any order).
        density.assign(subs, 0.0f);
        parallelRows(static_cast<int>(n), [&](int row) {
            const std::size_t t = static_cast<std::size_t>(row);
            const Tri& tri = tris[t];
            if (bounds[t] <= 0.0f) return;
            for (int sub = 0; sub < 2 * tri.k * tri.k; ++sub) {
                const int cellIndex = sub / 2;
                if (cellIndex / tri.k + cellIndex % tri.k + (sub % 2) > tri.k - 1) continue;  // no such sub
                glm::vec2 corner[3];
                subCorners(tri.k, sub, corner);
                const glm::vec2 points[4] = {corner[0], corner[1], corner[2],
                                             (corner[0] + corner[1] + corner[2]) / 3.0f};
                float best = 0.0f;
                for (const glm::vec2& uv : points)
                    for (int side = 0; side < 2; ++side) {
                        if ((sides[t] & (1 << side)) == 0) continue;
                        Hit h;
                        h.triangle = static_cast<std::uint32_t>(t);
                        h.u = uv.x, h.v = uv.y;
                        const glm::vec3 L =
                            rt.directDiffuse(rt.surface(h, side == 0 ? -normals[t] : normals[t]));
                        best = std::max({best, L.x, L.y, L.z});
                    }
                density[tri.first + static_cast<std::uint32_t>(sub)] = best + kFloor * bounds[t];
            }
        });
        cdf.resize(subs);
        for (std::size_t t = 0; t < n; ++t)
            for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(2 * tris[t].k * tris[t].k); ++k) {
                total += static_cast<double>(tris[t].subArea) * density[tris[t].first + k];
                cdf[tris[t].first + k] = total;
            }
    }
    // A point in proportion to area x density: its triangle and barycentrics.
    std::uint32_t pick(float u, float su, float sv, float& bu, float& bv) const {
        const double target = u * total;
        const std::size_t sub = std::min<std::size_t>(
            std::lower_bound(cdf.begin(), cdf.end(), target) - cdf.begin(), cdf.size() - 1);
        const auto it = std::upper_bound(tris.begin(), tris.end(), static_cast<std::uint32_t>(sub),
                                         [](std::uint32_t v, const Tri& t) { return v < t.first; });
        const std::uint32_t t = static_cast<std::uint32_t>(it - tris.begin()) - 1;
        glm::vec2 c[3];
        subCorners(tris[t].k, static_cast<int>(sub - tris[t].first), c);
        if (su + sv > 1.0f) {
            su = 1.0f - su;
            sv = 1.0f - sv;
        }
        const glm::vec2 uv = c[0] + su * (c[1] - c[0]) + sv * (c[2] - c[0]);
        bu = uv.x, bv = uv.y;
        return t;
    }
    // Area pdf of the point at barycentrics (u, v) of triangle t.
    double areaPdf(std::uint32_t t, float u, float v) const {
        if (total <= 0.0) return 0.0;
        const Tri& tri = tris[t];
        return density[tri.first + static_cast<std::uint32_t>(subIndex(tri.k, u, v))] / total;
    }
};

// Surface points the camera sees (a grid over the image), for the sampler's choice of sides.
std::vector<glm::vec3> receiverPoints(const RayTracer& rt, const ReferenceCamera& cam, int width,
                                      int height) {
    std::vector<glm::vec3> out;
    constexpr int kGrid = 24;
    for (int gy = 0; gy < kGrid; ++gy)
        for (int gx = 0; gx < kGrid; ++gx) {
            const int x = (2 * gx + 1) * width / (2 * kGrid), y = (2 * gy + 1) * height / (2 * kGrid);
            const glm::vec3 d = cam.rayThroughPixelCentre(x, y, width, height);
            Hit h;
            if (rt.closestHit(cam.position, d, 1e30f, h)) out.push_back(rt.surface(h, d).position);
        }
    return out;
}

}  // namespace

ImageF renderIndirectDiffuse(const RayTracer& rt, const ReferenceCamera& cam, int width, int height,
                             const ReferenceSettings& settings) {
    const scene::Scene& sc = rt.scene();
    const float eps = 1e-4f * std::max(1.0f, glm::length(sc.bounds.size()));
    const SurfaceSampler surfaces(rt, receiverPoints(rt, cam, width, height));
    // Multiple importance sampling (balance heuristic) of cosine-weighted directions and surface points.
    const int nh = settings.indirectSamples;
    const int na = surfaces.total > 0.0 ? settings.indirectSamples : 0;
    return renderPixels(width, height, [&](int x, int y) {
        Rng rng(settings.seed * 0x9E3779B1u + static_cast<std::uint64_t>(y) * width + x);
        const glm::vec3 d = cam.rayThroughPixelCentre(x, y, width, height);
        Hit h;
        glm::vec3 L(0.0f);
        if (rt.closestHit(cam.position, d, 1e30f, h)) {
            const auto s = rt.surface(h, d);
            const glm::vec3 n = s.normal;
            const glm::vec3 origin = s.position + n * eps;
            const glm::vec3 t = std::abs(n.x) < 0.9f ? glm::normalize(glm::cross(n, glm::vec3(1, 0, 0)))
                                                     : glm::normalize(glm::cross(n, glm::vec3(0, 1, 0)));
            const glm::vec3 b = glm::cross(n, t);
            glm::dvec3 irradiance(0.0);
            const int side = static_cast<int>(std::sqrt(static_cast<float>(nh)));
            for (int i = 0; i < nh; ++i) {
                const float u1 = i < side * side ? ((i % side) + rng.next()) / side : rng.next();
                const float u2 = i < side * side ? ((i / side) + rng.next()) / side : rng.next();
                const float r = std::sqrt(u1), phi = 2.0f * kPi * u2;
                const glm::vec3 w = glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b +
                                                   std::sqrt(std::max(0.0f, 1.0f - u1)) * n);
                Hit h2;
                if (!rt.closestHit(origin, w, 1e30f, h2)) continue;
                const auto s2 = rt.surface(h2, w);
                const glm::vec3 L1 = rt.directDiffuse(s2);
                const double cosX = std::max(0.0f, glm::dot(n, w));
                const double pH = cosX / kPi;
                const double cosY = std::abs(glm::dot(s2.normal, w));
                const double pA =
                    cosY > 0.0 ? surfaces.areaPdf(h2.triangle, h2.u, h2.v) * h2.t * h2.t / cosY : 0.0;
                const double weight = nh * pH / (nh * pH + na * pA);
                if (pH > 0.0) irradiance += glm::dvec3(L1) * (weight * cosX / pH / nh);
            }
            for (int j = 0; j < na; ++j) {
                const float pu = (static_cast<float>(j) + rng.next()) / static_cast<float>(na),
                            su = rng.next(), sv = rng.next();  // stratified over the sub-triangles
                float bu, bv;
                const std::uint32_t tri = surfaces.pick(pu, su, sv, bu, bv);
                const auto& V = sc.vertices;
                const auto& I = sc.indices;
                const glm::vec3 pa = V[I[3 * tri]].position, pb = V[I[3 * tri + 1]].position,
                                pc = V[I[3 * tri + 2]].position;
                const glm::vec3 py = pa + bu * (pb - pa) + bv * (pc - pa);
                glm::vec3 dv = py - s.position;
                const float dist = glm::length(dv);
                if (dist <= 2.0f * eps) continue;
                const glm::vec3 w = dv / dist;
                const double cosX = glm::dot(n, w);
                if (cosX <= 0.0) continue;
                // The point must be the first surface along w (the hit tells its triangle too).
                Hit h2;
                if (!rt.closestHit(origin, w, dist + eps, h2) || h2.triangle != tri) continue;
                const auto s2 = rt.surface(h2, w);
                const double cosY = std::abs(glm::dot(s2.normal, w));
                if (cosY <= 0.0) continue;
                const double pOmega = surfaces.areaPdf(tri, bu, bv) * h2.t * h2.t / cosY;
                if (pOmega <= 0.0) continue;  // a zero-density sub-triangle (only at u = 0 exactly)
                const double pH = cosX / kPi;
                const double weight = na * pOmega / (nh * pH + na * pOmega);
                irradiance += glm::dvec3(rt.directDiffuse(s2)) * (weight * cosX / pOmega / na);
            }
            L = s.albedo / kPi * glm::vec3(irradiance);
        }
        return L;
    });
}

std::optional<IdealCones> idealConesAtPixel(const RayTracer& rt, const ReferenceCamera& cam, int x, int y,
                                            int width, int height, const std::vector<glm::vec4>& cones,
                                            float aperture, int samplesPerCone, std::uint32_t seed) {
    const float eps = 1e-4f * std::max(1.0f, glm::length(rt.scene().bounds.size()));
    const float cosHalf = std::cos(0.5f * aperture);
    const auto frame = [](const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
        t = glm::normalize(glm::cross(n, std::abs(n.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
        b = glm::cross(n, t);
    };
    Rng rng(seed * 0x9E3779B1u + static_cast<std::uint64_t>(y) * width + x);
    const glm::vec3 d = cam.rayThroughPixelCentre(x, y, width, height);
    Hit h;
    if (!rt.closestHit(cam.position, d, 1e30f, h)) return std::nullopt;
    const auto s = rt.surface(h, d);
    IdealCones out;
    out.albedo = s.albedo;
    out.samplesPerCone = samplesPerCone;
    glm::vec3 t, b;
    frame(s.normal, t, b);
    for (const glm::vec4& c : cones) {
        const glm::vec3 axis = glm::normalize(t * c.x + b * c.y + s.normal * c.z);
        glm::vec3 at, ab;
        frame(axis, at, ab);
        glm::dvec3 sum(0.0);
        for (int k = 0; k < samplesPerCone; ++k) {
            const float ct = 1.0f - rng.next() * (1.0f - cosHalf);
            const float st = std::sqrt(std::max(0.0f, 1.0f - ct * ct)), phi = 2.0f * kPi * rng.next();
            const glm::vec3 w = at * (st * std::cos(phi)) + ab * (st * std::sin(phi)) + axis * ct;
            Hit h2;
            // Directions under the horizon see the surface itself: nothing.
            if (glm::dot(w, s.normal) <= 0.0f || !rt.closestHit(s.position + s.normal * eps, w, 1e30f, h2))
                continue;
            sum += glm::dvec3(rt.directDiffuse(rt.surface(h2, w)));
        }
        out.sums.push_back(sum);
    }
    return out;
}

ImageF renderIdealConeIndirect(const RayTracer& rt, const ReferenceCamera& cam, int width, int height,
                               const std::vector<glm::vec4>& cones, float aperture, int samplesPerCone,
                               std::uint32_t seed) {
    return std::move(renderIdealConeIndirectParts(rt, cam, width, height, cones,
                                                  std::vector<int>(cones.size(), 0), aperture, samplesPerCone,
                                                  seed)
                         .front());
}

std::vector<ImageF> renderIdealConeIndirectParts(const RayTracer& rt, const ReferenceCamera& cam, int width,
                                                 int height, const std::vector<glm::vec4>& cones,
                                                 const std::vector<int>& partOf, float aperture,
                                                 int samplesPerCone, std::uint32_t seed) {
    if (partOf.size() != cones.size() || partOf.empty())
        throw std::invalid_argument("renderIdealConeIndirectParts: a part for each cone");
    const int parts = *std::max_element(partOf.begin(), partOf.end()) + 1;
    std::vector<ImageF> out(
        static_cast<size_t>(parts),
        ImageF{width, height, std::vector<float>(static_cast<size_t>(width) * height * 4, 0.0f)});
    parallelRows(height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            const auto ideal =
                idealConesAtPixel(rt, cam, x, y, width, height, cones, aperture, samplesPerCone, seed);
            for (int k = 0; k < parts; ++k) {
                glm::dvec3 irradiance(0.0);
                for (size_t i = 0; ideal && i < cones.size(); ++i)
                    if (partOf[i] == k)
                        irradiance += static_cast<double>(cones[i].w) * ideal->sums[i] /
                                      static_cast<double>(samplesPerCone);
                const glm::vec3 L = ideal ? ideal->albedo / kPi * glm::vec3(irradiance) : glm::vec3(0.0f);
                float* p = out[static_cast<size_t>(k)].at(x, y);
                p[0] = L.x;
                p[1] = L.y;
                p[2] = L.z;
                p[3] = 1.0f;
            }
        }
    });
    return out;
}

}  // namespace svogi::cpu
