#include "support/RoomSuite.h"

#include <glm/gtc/constants.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

#include "support/GltfWriter.h"

namespace svogi::test {
namespace {

// splitmix64: the same numbers on every compiler and standard library.
class SuiteRng {
  public:
    // The seed is mixed first: consecutive seeds would otherwise give the same stream shifted by one.
    explicit SuiteRng(std::uint64_t seed) : s_(mix(mix(seed ^ 0x632BE59BD9B4E019ull))) {}
    std::uint64_t next() { return mix(s_ += 0x9E3779B97F4A7C15ull); }
    float uniform(float lo, float hi) {
        return lo + (hi - lo) * static_cast<float>(next() >> 40) / 16777216.0f;
    }
    int pick(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
    bool chance(float p) { return uniform(0.0f, 1.0f) < p; }

  private:
    static std::uint64_t mix(std::uint64_t z) {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    std::uint64_t s_;
};

template <typename... A>
std::string format(const char* f, A... a) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a...);
    return buf;
}

// Triangles gathered per material, written as one primitive each.
class Geometry {
  public:
    explicit Geometry(GltfWriter& w, int faceSplit = 1) : w_(w), split_(faceSplit) {}
    int material(const TestMaterial& m) { return w_.addMaterial(m); }

    // A box, rotated by `yaw` about +Y through its centre; faces counter-clockwise seen from outside.
    void box(const glm::vec3& centre, const glm::vec3& half, float yaw, int material) {
        const float c = std::cos(yaw), s = std::sin(yaw);
        const auto world = [&](glm::vec3 l) {
            l *= half;
            return centre + glm::vec3(c * l.x + s * l.z, l.y, -s * l.x + c * l.z);
        };
        auto& tris = tris_[material];
        for (int axis = 0; axis < 3; ++axis)
            for (int sign : {1, -1}) {
                glm::vec3 a(0.0f), u(0.0f), v(0.0f);
                a[axis] = static_cast<float>(sign);
                u[(axis + 1) % 3] = 1.0f;
                v[(axis + 2) % 3] = 1.0f;
                if (sign < 0) std::swap(u, v);  // u x v points out of the face
                const float step = 2.0f / static_cast<float>(split_);
                for (int i = 0; i < split_; ++i)
                    for (int j = 0; j < split_; ++j) {
                        const glm::vec3 lo = a + u * (-1.0f + step * static_cast<float>(i)) +
                                             v * (-1.0f + step * static_cast<float>(j));
                        const glm::vec3 q[4] = {world(lo), world(lo + step * u), world(lo + step * (u + v)),
                                                world(lo + step * v)};
                        for (int k : {0, 1, 2, 0, 2, 3}) tris.push_back(q[k]);
                    }
            }
    }
    void box(const glm::vec3& lo, const glm::vec3& hi, int material) {
        box(0.5f * (lo + hi), 0.5f * (hi - lo), 0.0f, material);
    }
    // The slab [lo, hi] without the hole [holeLo, holeHi] (the hole spans the slab along `normalAxis`).
    void slabWithHole(glm::vec3 lo, glm::vec3 hi, int normalAxis, glm::vec3 holeLo, glm::vec3 holeHi,
                      int material) {
        const int u = (normalAxis + 1) % 3, v = (normalAxis + 2) % 3;
        auto piece = [&](float u0, float u1, float v0, float v1) {
            if (u1 - u0 <= 1e-4f || v1 - v0 <= 1e-4f) return;
            glm::vec3 a = lo, b = hi;
            a[u] = u0, b[u] = u1, a[v] = v0, b[v] = v1;
            box(a, b, material);
        };
        piece(lo[u], holeLo[u], lo[v], hi[v]);
        piece(holeHi[u], hi[u], lo[v], hi[v]);
        piece(holeLo[u], holeHi[u], lo[v], holeLo[v]);
        piece(holeLo[u], holeHi[u], holeHi[v], hi[v]);
    }
    void flush() {
        for (auto& [m, t] : tris_) w_.addTriangles(t, {}, m);
        tris_.clear();
    }

  private:
    GltfWriter& w_;
    int split_;
    std::map<int, std::vector<glm::vec3>> tris_;
};

const glm::vec3 kWhite(0.725f, 0.71f, 0.68f);
const std::array<std::pair<const char*, glm::vec3>, 6> kWallColours = {{{"red", {0.63f, 0.065f, 0.05f}},
                                                                        {"green", {0.14f, 0.45f, 0.091f}},
                                                                        {"blue", {0.08f, 0.16f, 0.55f}},
                                                                        {"yellow", {0.7f, 0.6f, 0.1f}},
                                                                        {"white", kWhite},
                                                                        {"grey", {0.3f, 0.3f, 0.3f}}}};

TestMaterial diffuse(const glm::vec4& colour) {
    TestMaterial m;
    m.baseColor = colour;
    return m;
}

glm::vec3 sunTravel(float elevation, float azimuth) {
    return glm::normalize(glm::vec3(std::cos(elevation) * std::cos(azimuth), -std::sin(elevation),
                                    std::cos(elevation) * std::sin(azimuth)));
}

// Whether the ray from `from` along `travel` meets the floor (y = 0) well inside the room.
bool landsInside(const glm::vec3& from, const glm::vec3& travel) {
    const glm::vec3 p = from + travel * (from.y / -travel.y);
    return std::abs(p.x) < 0.8f && std::abs(p.z) < 0.8f;
}

SuiteRoom finish(GltfWriter& w, const std::filesystem::path& dir, std::string name, std::string description) {
    SuiteRoom r;
    r.gltf = w.write(dir, name);
    r.name = std::move(name);
    r.description = std::move(description);
    r.hash = fileHash(r.gltf);
    return r;
}

}  // namespace

std::uint64_t fileHash(const std::filesystem::path& gltf) {
    std::uint64_t h = 0xCBF29CE484222325ull;
    for (const auto& f : {gltf, std::filesystem::path(gltf).replace_extension(".bin")}) {
        std::ifstream in(f, std::ios::binary);
        for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
            h ^= static_cast<unsigned char>(*it);
            h *= 0x100000001B3ull;
        }
    }
    return h;
}

std::filesystem::path suiteReferenceDir() {
    return std::filesystem::path(SVOGI_SOURCE_DIR) / "tests/suite/references";
}

SuiteRoom writeSuiteRoom(std::uint32_t seed, const std::filesystem::path& dir, int faceSplit) {
    SuiteRng rng(seed);
    GltfWriter w;
    Geometry g(w, faceSplit);
    std::string what;

    // Walls at least two leaf voxels thick at 128^3 (a voxel is about 1.8 cm here).
    const float t = std::array{0.04f, 0.06f, 0.1f}[rng.pick(3)];
    const auto& [leftName, leftColour] = kWallColours[rng.pick(6)];
    const auto& [rightName, rightColour] = kWallColours[rng.pick(6)];
    const glm::vec3 backColour = rng.chance(0.3f) ? kWallColours[rng.pick(6)].second : kWhite;
    const int white = g.material(diffuse(glm::vec4(kWhite, 1.0f)));
    const int left = g.material(diffuse(glm::vec4(leftColour, 1.0f)));
    const int right = g.material(diffuse(glm::vec4(rightColour, 1.0f)));
    const int back = g.material(diffuse(glm::vec4(backColour, 1.0f)));
    what += format("walls %.2f m, left %s, right %s; ", t, leftName, rightName);

    // Lighting: every kind lands in both halves of the suite.
    enum Kind { kCeilingSun, kWallSun, kCeilingPanel, kWallStrip, kFloorPanel, kSunAndStrip, kKinds };
    const Kind kind = static_cast<Kind>((seed - 1) % kKinds);
    const bool ceilingHole = kind == kCeilingSun || kind == kSunAndStrip;
    glm::vec3 holeLo(0.0f), holeHi(0.0f);
    if (ceilingHole) {
        const glm::vec2 size(rng.uniform(0.3f, 1.1f), rng.uniform(0.25f, 0.9f));
        const glm::vec2 c(rng.uniform(-0.4f, 0.4f), rng.uniform(-0.5f, 0.2f));
        holeLo = glm::vec3(c.x - 0.5f * size.x, 0.0f, c.y - 0.5f * size.y);
        holeHi = glm::vec3(c.x + 0.5f * size.x, 0.0f, c.y + 0.5f * size.y);
        what += format("ceiling opening %.2f x %.2f m; ", size.x, size.y);
    }
    // Floor, ceiling (maybe open), back, left and right walls; open towards +Z like the Cornell rooms.
    g.box({-1 - t, -t, -1 - t}, {1 + t, 0, 1}, white);
    if (ceilingHole)
        g.slabWithHole({-1 - t, 2, -1 - t}, {1 + t, 2 + t, 1}, 1, holeLo, holeHi, white);
    else
        g.box({-1 - t, 2, -1 - t}, {1 + t, 2 + t, 1}, white);
    int wallHole = -1;  // 0 left, 1 right, 2 back
    glm::vec3 wLo(0.0f), wHi(0.0f);
    if (kind == kWallSun) {
        wallHole = rng.pick(3);
        const glm::vec2 size(rng.uniform(0.3f, 1.0f), rng.uniform(0.3f, 0.9f));  // along the wall, height
        const float along = rng.uniform(-0.4f, 0.4f), height = rng.uniform(0.7f, 1.4f);
        wLo = glm::vec3(along - 0.5f * size.x, height - 0.5f * size.y, along - 0.5f * size.x);
        wHi = glm::vec3(along + 0.5f * size.x, height + 0.5f * size.y, along + 0.5f * size.x);
        what += format("%s wall opening %.2f x %.2f m; ", std::array{"left", "right", "back"}[wallHole],
                       size.x, size.y);
    }
    if (wallHole == 2)
        g.slabWithHole({-1 - t, 0, -1 - t}, {1 + t, 2, -1}, 2, wLo, wHi, back);
    else
        g.box({-1 - t, 0, -1 - t}, {1 + t, 2, -1}, back);
    for (int side = 0; side < 2; ++side) {
        const float x0 = side == 0 ? -1 - t : 1, x1 = side == 0 ? -1 : 1 + t;
        const int m = side == 0 ? left : right;
        if (wallHole == side)
            g.slabWithHole({x0, 0, -1}, {x1, 2, 1}, 0, wLo, wHi, m);
        else
            g.box({x0, 0, -1}, {x1, 2, 1}, m);
    }

    // Light sources.
    if (ceilingHole) {
        // Travelling towards +Z at 50-85 degrees: through the opening onto the floor and walls, not in
        // through the open front.
        // The beam through the opening's centre lands inside the room (most of it otherwise leaves through
        // the open front, and the room's indirect light is then mostly what leaks in from the sunlit roof).
        const glm::vec3 centre(0.5f * (holeLo.x + holeHi.x), 2.0f, 0.5f * (holeLo.z + holeHi.z));
        float el = 0.0f, az = 0.0f;
        for (int tries = 0; tries < 64; ++tries) {
            el = glm::radians(rng.uniform(50.0f, 85.0f));
            az = glm::radians(rng.uniform(20.0f, 160.0f));
            if (landsInside(centre, sunTravel(el, az))) break;
        }
        const float lux = rng.uniform(1.5f, 12.0f);
        w.addSun(sunTravel(el, az), lux);
        what += format("sun %.0f deg high, %.1f lux; ", glm::degrees(el), lux);
    }
    if (kind == kWallSun) {
        // Low sun through the wall opening, travelling away from the open front (+Z component >= 0).
        const float along = 0.5f * (wLo.x + wHi.x), height = 0.5f * (wLo.y + wHi.y);
        const glm::vec3 centre = wallHole == 0   ? glm::vec3(-1.0f, height, along)
                                 : wallHole == 1 ? glm::vec3(1.0f, height, along)
                                                 : glm::vec3(along, height, -1.0f);
        float el = 0.0f, az = 0.0f;
        for (int tries = 0; tries < 64; ++tries) {
            el = glm::radians(rng.uniform(15.0f, 40.0f));
            az = wallHole == 0   ? glm::radians(rng.uniform(0.0f, 60.0f))
                 : wallHole == 1 ? glm::radians(rng.uniform(120.0f, 180.0f))
                                 : glm::radians(rng.uniform(60.0f, 120.0f));
            if (landsInside(centre, sunTravel(el, az))) break;
        }
        const float lux = rng.uniform(1.5f, 12.0f);
        w.addSun(sunTravel(el, az), lux);
        what += format("sun %.0f deg high, %.1f lux; ", glm::degrees(el), lux);
    }
    const auto emitter = [&](float strength) {
        const glm::vec3 tint(rng.uniform(0.8f, 1.0f), rng.uniform(0.7f, 1.0f), rng.uniform(0.6f, 1.0f));
        TestMaterial m = diffuse(glm::vec4(kWhite, 1.0f));
        m.emissive = tint;
        m.emissiveStrength = strength;
        return g.material(m);
    };
    if (kind == kCeilingPanel) {
        const glm::vec2 size(rng.uniform(0.15f, 0.8f), rng.uniform(0.15f, 0.8f));
        const float strength = rng.uniform(4.0f, 40.0f);
        const glm::vec2 c(rng.uniform(-0.5f, 0.5f), rng.uniform(-0.5f, 0.5f));
        g.box({c.x, 2.0f - 0.005f - 0.015f, c.y}, {0.5f * size.x, 0.015f, 0.5f * size.y}, 0.0f,
              emitter(strength));
        what += format("ceiling panel %.2f x %.2f m, radiance %.0f; ", size.x, size.y, strength);
    }
    if (kind == kWallStrip || kind == kSunAndStrip) {
        const int wall = rng.pick(3);
        const float length = rng.uniform(0.5f, 1.8f), height = rng.uniform(0.04f, 0.15f);
        const float y = rng.chance(0.5f) ? rng.uniform(0.1f, 0.5f) : rng.uniform(1.2f, 1.85f);
        const float strength =
            rng.uniform(kind == kSunAndStrip ? 2.0f : 5.0f, kind == kSunAndStrip ? 8.0f : 30.0f);
        const float along = rng.uniform(-0.9f + 0.5f * length, 0.9f - 0.5f * length);
        const int m = emitter(strength);
        const float d = 0.015f;  // half its depth off the wall
        if (wall == 2)
            g.box({along, y, -1 + d + 0.002f}, {0.5f * length, 0.5f * height, d}, 0.0f, m);
        else
            g.box({wall == 0 ? -1 + d + 0.002f : 1 - d - 0.002f, y, along}, {d, 0.5f * height, 0.5f * length},
                  0.0f, m);
        what += format("%s-wall strip %.2f x %.2f m at %.2f m, radiance %.1f; ",
                       std::array{"left", "right", "back"}[wall], length, height, y, strength);
    }
    if (kind == kFloorPanel) {
        const glm::vec2 size(rng.uniform(0.2f, 0.7f), rng.uniform(0.2f, 0.7f));
        const float strength = rng.uniform(3.0f, 20.0f);
        const glm::vec2 c(rng.uniform(-0.5f, 0.5f), rng.uniform(-0.5f, 0.3f));
        g.box({c.x, 0.015f + 0.002f, c.y}, {0.5f * size.x, 0.015f, 0.5f * size.y}, 0.0f, emitter(strength));
        what += format("floor panel %.2f x %.2f m, radiance %.0f; ", size.x, size.y, strength);
    }

    // Blocks: varied size, rotation and colour; sometimes one stands a few voxels off a wall (a narrow gap).
    const int blocks = 1 + rng.pick(3);
    for (int b = 0; b < blocks; ++b) {
        const glm::vec3 half(rng.uniform(0.1f, 0.3f), rng.uniform(0.1f, 0.6f), rng.uniform(0.1f, 0.3f));
        const glm::vec3 colour(rng.uniform(0.1f, 0.85f), rng.uniform(0.1f, 0.85f), rng.uniform(0.1f, 0.85f));
        const int m = g.material(diffuse(glm::vec4(colour, 1.0f)));
        if (b == 0 && rng.chance(0.5f)) {
            const float gap = rng.uniform(1.5f, 4.0f) * 0.018f;
            const int wall = rng.pick(3);
            const float along = rng.uniform(-0.5f, 0.5f);
            const glm::vec3 c = wall == 2   ? glm::vec3(along, half.y, -1 + gap + half.z)
                                : wall == 0 ? glm::vec3(-1 + gap + half.x, half.y, along)
                                            : glm::vec3(1 - gap - half.x, half.y, along);
            g.box(c, half, 0.0f, m);
            what += format("block %.2f m high %.3f m off the %s wall; ", 2 * half.y, gap,
                           std::array{"left", "right", "back"}[wall]);
        } else {
            const glm::vec3 c(rng.uniform(-0.6f, 0.6f), half.y, rng.uniform(-0.6f, 0.5f));
            const float yaw = rng.uniform(0.0f, 0.5f * glm::pi<float>());
            g.box(c, half, yaw, m);
            what += format("block %.2f m high turned %.0f deg; ", 2 * half.y, glm::degrees(yaw));
        }
    }
    g.flush();

    const glm::vec3 eye(rng.uniform(-0.3f, 0.3f), rng.uniform(0.4f, 1.7f), rng.uniform(3.6f, 4.2f));
    const glm::vec3 target(0.0f, rng.uniform(0.8f, 1.2f), 0.0f);
    w.addCamera("front", eye, target, rng.uniform(0.55f, 0.65f));
    what += format("camera %.2f m high", eye.y);
    const std::string name = format("room-%02u", seed);
    return finish(w, dir, faceSplit > 1 ? name + format("-split%d", faceSplit) : name, what);
}

SuiteRoom writeSealedRoom(std::uint32_t seed, const std::filesystem::path& dir) {
    SuiteRng rng(seed);
    GltfWriter w;
    Geometry g(w);
    const float t = std::array{0.04f, 0.06f, 0.1f}[rng.pick(3)];
    const glm::vec3 half(rng.uniform(0.7f, 1.0f), rng.uniform(0.8f, 1.0f), rng.uniform(0.7f, 1.0f));
    const int white = g.material(diffuse(glm::vec4(kWhite, 1.0f)));
    const int colour = g.material(diffuse(glm::vec4(kWallColours[rng.pick(4)].second, 1.0f)));
    // The ground slab under everything, then a closed box standing on it: floor, ceiling and four walls.
    g.box({-3, -0.1f, -3}, {3, 0, 3}, white);
    const glm::vec3 lo(-half.x, 0, -half.z), hi(half.x, 2 * half.y, half.z);
    g.box({lo.x - t, 2 * half.y, lo.z - t}, {hi.x + t, 2 * half.y + t, hi.z + t}, white);  // ceiling
    g.box({lo.x - t, 0, lo.z - t}, {hi.x + t, 2 * half.y, lo.z}, white);                   // back
    g.box({lo.x - t, 0, hi.z}, {hi.x + t, 2 * half.y, hi.z + t}, white);                   // front
    g.box({lo.x - t, 0, lo.z}, {lo.x, 2 * half.y, hi.z}, colour);                          // left
    g.box({hi.x, 0, lo.z}, {hi.x + t, 2 * half.y, hi.z}, colour);                          // right
    // A block inside, so that the inside view is not a bare box.
    g.box({rng.uniform(-0.3f, 0.3f), 0.2f, rng.uniform(-0.4f, 0.0f)}, {0.2f, 0.2f, 0.2f},
          rng.uniform(0.0f, 1.5f), white);
    g.flush();
    const float el = glm::radians(rng.uniform(25.0f, 75.0f)), az = glm::radians(rng.uniform(0.0f, 360.0f));
    const float lux = rng.uniform(2.0f, 10.0f);
    w.addSun(sunTravel(el, az), lux);
    w.addCamera("inside", {0.0f, half.y, hi.z - 0.2f}, {0.0f, 0.9f * half.y, lo.z}, 1.2f);
    w.addCamera("outside", {0.0f, 3.5f, 6.5f}, {0.0f, 1.0f, 0.0f}, 0.7f);
    return finish(w, dir, format("sealed-%u", seed),
                  format("sealed room %.2f x %.2f x %.2f m, walls %.2f m, sun %.0f deg high, %.1f lux",
                         2 * half.x, 2 * half.y, 2 * half.z, t, glm::degrees(el), lux));
}

}  // namespace svogi::test
