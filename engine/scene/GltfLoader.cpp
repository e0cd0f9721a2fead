// glTF 2.0 import through tinygltf. Every accessor is validated against its buffer before it is read (with
// arithmetic that cannot wrap), the node graph is checked to be a set of disjoint trees and walked without
// recursion, and every value is held to its specification's range, so a malformed file becomes a SceneError
// naming the file, the JSON path and the problem instead of a crash, a hang or a wrong image.
#include <tiny_gltf.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <spdlog/spdlog.h>
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <limits>
#include <set>
#include <sstream>

#include "scene/Scene.h"

namespace svogi::scene {

namespace {

// Limits, stated in docs/platform.md and enforced before the work: an image's side and pixel count (decoding
// a larger one is refused, the material falls back to its factors), and the triangles of a scene.
constexpr int kMaxImageSide = 16384;
constexpr std::size_t kMaxNodes = std::size_t(1) << 22;  // 4 M glTF nodes

constexpr std::array kSupportedExtensions = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};

// a + b and a * b, or nothing when the result does not fit in size_t (offsets from the file are untrusted).
std::optional<size_t> add(size_t a, size_t b) {
    size_t r = 0;
    if (__builtin_add_overflow(a, b, &r)) return std::nullopt;
    return r;
}
std::optional<size_t> mul(size_t a, size_t b) {
    size_t r = 0;
    if (__builtin_mul_overflow(a, b, &r)) return std::nullopt;
    return r;
}

// A JSON number from the file as an index: nothing unless it is a whole number of an existing element.
std::optional<size_t> indexOf(double v, size_t count) {
    if (!std::isfinite(v) || v < 0.0 || v != std::floor(v) || v >= static_cast<double>(count))
        return std::nullopt;
    return static_cast<size_t>(v);
}

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

struct Context {
    const tinygltf::Model& model;
    std::string file;  // for messages
    Scene& scene;

    [[noreturn]] void fail(const std::string& problem) const { throw SceneError(file + ": " + problem); }
    void warn(const std::string& message) const {
        scene.warnings.push_back(message);
        spdlog::warn("{}: {}", file, message);
    }
};

// Decodes every image with stb_image; an image that cannot be decoded becomes empty (a warning follows when
// a material uses it), so a broken texture never stops the scene from loading.
bool decodeImage(tinygltf::Image* image, const int index, std::string* /*err*/, std::string* warn, int, int,
                 const unsigned char* bytes, int size, void*) {
    int w = 0, h = 0, comp = 0;
    // Sized before it is decoded: a small file can claim a huge image.
    if (stbi_info_from_memory(bytes, size, &w, &h, &comp) &&
        (w > kMaxImageSide || h > kMaxImageSide ||
         static_cast<long long>(w) * h > static_cast<long long>(kMaxImageSide) * kMaxImageSide / 4)) {
        if (warn)
            *warn += "image[" + std::to_string(index) + "] '" + image->uri + "' is " + std::to_string(w) +
                     "x" + std::to_string(h) + ", over the limit of " + std::to_string(kMaxImageSide) +
                     " per side and " + std::to_string(kMaxImageSide / 2) + "^2 pixels; not used\n";
        image->width = image->height = 0;
        image->image.clear();
        return true;
    }
    unsigned char* pixels = stbi_load_from_memory(bytes, size, &w, &h, &comp, 4);
    if (!pixels) {
        if (warn)
            *warn += "image[" + std::to_string(index) + "] '" + image->uri + "' cannot be decoded (" +
                     stbi_failure_reason() + ")\n";
        image->width = image->height = 0;
        image->image.clear();
        return true;
    }
    image->width = w;
    image->height = h;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(pixels, pixels + static_cast<size_t>(w) * h * 4);
    stbi_image_free(pixels);
    return true;
}

int componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        case TINYGLTF_TYPE_MAT4:
            return 16;
        default:
            return 0;
    }
}

int componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

// A checked view of an accessor's elements.
struct AccessorView {
    const unsigned char* data = nullptr;
    size_t count = 0;
    size_t stride = 0;
    int components = 0;
    int componentType = 0;
    bool normalized = false;

    double component(size_t i, int c) const {
        const unsigned char* p = data + i * stride + static_cast<size_t>(c) * componentSize(componentType);
        switch (componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                float v;
                std::memcpy(&v, p, 4);
                return v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
                uint32_t v;
                std::memcpy(&v, p, 4);
                return normalized ? v / 4294967295.0 : v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t v;
                std::memcpy(&v, p, 2);
                return normalized ? v / 65535.0 : v;
            }
            case TINYGLTF_COMPONENT_TYPE_SHORT: {
                int16_t v;
                std::memcpy(&v, p, 2);
                return normalized ? std::max(v / 32767.0, -1.0) : v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                return normalized ? p[0] / 255.0 : p[0];
            case TINYGLTF_COMPONENT_TYPE_BYTE: {
                int8_t v;
                std::memcpy(&v, p, 1);
                return normalized ? std::max(v / 127.0, -1.0) : v;
            }
            default:
                return 0.0;
        }
    }
    glm::vec4 vec(size_t i) const {
        glm::vec4 v(0.0f, 0.0f, 0.0f, 1.0f);
        for (int c = 0; c < std::min(components, 4); ++c) v[c] = static_cast<float>(component(i, c));
        return v;
    }
};

AccessorView viewAccessor(const Context& ctx, int index, const std::string& what) {
    const auto& m = ctx.model;
    if (index < 0 || static_cast<size_t>(index) >= m.accessors.size())
        ctx.fail(what + " refers to accessor " + std::to_string(index) + ", which does not exist");
    const auto& a = m.accessors[static_cast<size_t>(index)];
    const std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
    if (a.sparse.isSparse) ctx.fail(name + " is sparse, which is not supported");
    AccessorView v;
    v.count = a.count;
    v.components = componentCount(a.type);
    v.componentType = a.componentType;
    v.normalized = a.normalized;
    const int csize = componentSize(a.componentType);
    if (v.components == 0 || csize == 0) ctx.fail(name + " has an invalid type or component type");
    if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= m.bufferViews.size())
        ctx.fail(name + " has no valid bufferView");
    const auto& bv = m.bufferViews[static_cast<size_t>(a.bufferView)];
    if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= m.buffers.size())
        ctx.fail("bufferView " + std::to_string(a.bufferView) + " refers to a buffer that does not exist");
    const auto& buffer = m.buffers[static_cast<size_t>(bv.buffer)];
    const std::string bvName = "bufferViews[" + std::to_string(a.bufferView) + "]";
    const auto bvEnd = add(bv.byteOffset, bv.byteLength);
    if (!bvEnd || *bvEnd > buffer.data.size())
        ctx.fail(bvName + " is out of range of buffers[" + std::to_string(bv.buffer) + "] (offset " +
                 std::to_string(bv.byteOffset) + " + length " + std::to_string(bv.byteLength) + " > " +
                 std::to_string(buffer.data.size()) + " bytes)");
    const size_t elementSize = static_cast<size_t>(v.components) * csize;
    v.stride = bv.byteStride ? bv.byteStride : elementSize;
    if (v.stride < elementSize) ctx.fail(name + ": byteStride is smaller than an element");
    if (a.count > 0) {
        // byteOffset + stride * (count - 1) + elementSize <= byteLength, without wrapping.
        const auto last = mul(v.stride, a.count - 1);
        const auto end = last ? add(*last, elementSize) : std::nullopt;
        const auto total = end ? add(*end, a.byteOffset) : std::nullopt;
        if (!total || *total > bv.byteLength)
            ctx.fail(name + " is out of range of " + bvName + " (" + std::to_string(a.count) +
                     " elements of " + std::to_string(elementSize) + " bytes, stride " +
                     std::to_string(v.stride) + ", offset " + std::to_string(a.byteOffset) + ", view of " +
                     std::to_string(bv.byteLength) + " bytes)");
    } else if (a.byteOffset > bv.byteLength) {
        ctx.fail(name + " starts past the end of " + bvName);
    }
    v.data = buffer.data.data() + bv.byteOffset + a.byteOffset;
    return v;
}

glm::mat4 localTransform(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i)
            glm::value_ptr(m)[i] = static_cast<float>(n.matrix[static_cast<size_t>(i)]);
        return m;
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (n.translation.size() == 3)
        t = glm::translate(glm::mat4(1.0f), glm::vec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4)
        r = glm::mat4_cast(glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                                     static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2])));
    if (n.scale.size() == 3) s = glm::scale(glm::mat4(1.0f), glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
    return t * r * s;
}

Wrap toWrap(int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return Wrap::Clamp;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return Wrap::Mirror;
        default:
            return Wrap::Repeat;
    }
}

TextureRef textureRef(const Context& ctx, int textureIndex, int texCoord, const std::string& what) {
    TextureRef ref;
    if (textureIndex < 0) return ref;
    const auto& m = ctx.model;
    if (static_cast<size_t>(textureIndex) >= m.textures.size())
        ctx.fail(what + " refers to texture " + std::to_string(textureIndex) + ", which does not exist");
    if (texCoord != 0)
        ctx.warn(what + " uses TEXCOORD_" + std::to_string(texCoord) + "; TEXCOORD_0 is used instead");
    const auto& tex = m.textures[static_cast<size_t>(textureIndex)];
    if (tex.source < 0 || static_cast<size_t>(tex.source) >= m.images.size()) {
        ctx.warn(what + ": texture " + std::to_string(textureIndex) +
                 " has no image; a neutral value is used");
        return ref;
    }
    const auto& img = m.images[static_cast<size_t>(tex.source)];
    if (img.image.empty() || img.width <= 0 || img.height <= 0) {
        const std::string name = img.uri.empty() ? img.name : img.uri;
        ctx.warn(what + ": image '" + name + "' is missing or cannot be decoded; a neutral value is used");
        return ref;
    }
    ref.image = tex.source;
    if (tex.sampler >= 0 && static_cast<size_t>(tex.sampler) < m.samplers.size()) {
        ref.wrapS = toWrap(m.samplers[static_cast<size_t>(tex.sampler)].wrapS);
        ref.wrapT = toWrap(m.samplers[static_cast<size_t>(tex.sampler)].wrapT);
    }
    return ref;
}

void loadMaterials(const Context& ctx) {
    for (size_t i = 0; i < ctx.model.materials.size(); ++i) {
        const auto& src = ctx.model.materials[i];
        Material mat;
        mat.name = src.name.empty() ? "material " + std::to_string(i) : src.name;
        const std::string what = "material '" + mat.name + "'";
        const auto& pbr = src.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4)
            mat.baseColorFactor = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                            pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
        mat.metallic = static_cast<float>(pbr.metallicFactor);
        mat.roughness = static_cast<float>(pbr.roughnessFactor);
        if (src.emissiveFactor.size() == 3)
            mat.emissiveFactor =
                glm::vec3(src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]);
        if (auto it = src.extensions.find("KHR_materials_emissive_strength"); it != src.extensions.end()) {
            const auto& v = it->second.Get("emissiveStrength");
            if (v.IsNumber()) mat.emissiveStrength = static_cast<float>(v.GetNumberAsDouble());
        }
        // The specification's ranges (glTF 2.0 material schema, KHR_materials_emissive_strength).
        const std::string path = "materials[" + std::to_string(i) + "]";
        auto unit = [&](const std::vector<double>& v, const char* field) {
            for (double c : v)
                if (!(c >= 0.0 && c <= 1.0))
                    ctx.fail(path + "." + field + " has " + number(c) + ", outside 0..1");
        };
        unit(pbr.baseColorFactor, "pbrMetallicRoughness.baseColorFactor");
        unit({pbr.metallicFactor}, "pbrMetallicRoughness.metallicFactor");
        unit({pbr.roughnessFactor}, "pbrMetallicRoughness.roughnessFactor");
        unit(src.emissiveFactor, "emissiveFactor");
        if (!(mat.emissiveStrength >= 0.0f) || !std::isfinite(mat.emissiveStrength))
            ctx.fail(path + ".extensions.KHR_materials_emissive_strength.emissiveStrength is " +
                     number(mat.emissiveStrength) + ", not a finite number >= 0");
        if (!(src.alphaCutoff >= 0.0) || !std::isfinite(src.alphaCutoff))
            ctx.fail(path + ".alphaCutoff is " + number(src.alphaCutoff) + ", not a finite number >= 0");
        if (!std::isfinite(src.normalTexture.scale))
            ctx.fail(path + ".normalTexture.scale is not a finite number");
        mat.alphaCutoff = static_cast<float>(src.alphaCutoff);
        if (src.alphaMode == "MASK")
            mat.alphaMode = AlphaMode::Mask;
        else if (src.alphaMode == "BLEND")
            mat.alphaMode = AlphaMode::Blend;
        mat.doubleSided = src.doubleSided;
        mat.normalScale = static_cast<float>(src.normalTexture.scale);
        mat.baseColor = textureRef(ctx, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                   what + " baseColorTexture");
        mat.metallicRoughness =
            textureRef(ctx, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                       what + " metallicRoughnessTexture");
        mat.normal =
            textureRef(ctx, src.normalTexture.index, src.normalTexture.texCoord, what + " normalTexture");
        mat.emissive = textureRef(ctx, src.emissiveTexture.index, src.emissiveTexture.texCoord,
                                  what + " emissiveTexture");
        ctx.scene.materials.push_back(std::move(mat));
    }
}

// Flat normals for a triangle list without NORMAL (the glTF rule), after un-indexing.
// `origin`: which accessor element each vertex came from, rewritten for the new vertices.
void generateFlatNormals(std::vector<Vertex>& verts, std::vector<uint32_t>& idx,
                         std::vector<uint32_t>& origin) {
    std::vector<Vertex> flat;
    std::vector<uint32_t> flatOrigin;
    flat.reserve(idx.size());
    flatOrigin.reserve(idx.size());
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
        for (size_t c = 0; c < 3; ++c) flatOrigin.push_back(origin[idx[t + c]]);
        Vertex a = verts[idx[t]], b = verts[idx[t + 1]], c = verts[idx[t + 2]];
        glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : glm::vec3(0, 1, 0);
        a.normal = b.normal = c.normal = n;
        flat.push_back(a);
        flat.push_back(b);
        flat.push_back(c);
    }
    verts = std::move(flat);
    origin = std::move(flatOrigin);
    idx.resize(verts.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<uint32_t>(i);
}

// Per-vertex tangents from UV gradients (accumulated over the triangles), orthogonalised against N.
void generateTangents(std::vector<Vertex>& verts, const std::vector<uint32_t>& idx) {
    std::vector<glm::vec3> tan(verts.size(), glm::vec3(0.0f)), bit(verts.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
        const Vertex &a = verts[idx[t]], &b = verts[idx[t + 1]], &c = verts[idx[t + 2]];
        const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-20f) continue;
        const float r = 1.0f / det;
        const glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) * r;
        const glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) * r;
        for (int k = 0; k < 3; ++k) {
            tan[idx[t + static_cast<size_t>(k)]] += sdir;
            bit[idx[t + static_cast<size_t>(k)]] += tdir;
        }
    }
    for (size_t i = 0; i < verts.size(); ++i) {
        const glm::vec3 n = verts[i].normal;
        glm::vec3 t = tan[i] - n * glm::dot(n, tan[i]);
        if (glm::dot(t, t) < 1e-12f) {  // no usable UVs: any vector perpendicular to N
            t = std::abs(n.x) < 0.9f ? glm::cross(n, glm::vec3(1, 0, 0)) : glm::cross(n, glm::vec3(0, 1, 0));
        }
        t = glm::normalize(t);
        const float w = glm::dot(glm::cross(n, t), bit[i]) < 0.0f ? -1.0f : 1.0f;
        verts[i].tangent = glm::vec4(t, w);
    }
}

// A primitive's morph targets as deltas per vertex (POSITION and NORMAL; a missing one is zero): target j's
// delta of vertex i at j * count + i. Returns the number of targets.
size_t readMorphTargets(const Context& ctx, const tinygltf::Primitive& prim, size_t count,
                        const std::string& what, std::vector<glm::vec3>& positions,
                        std::vector<glm::vec3>& normals) {
    for (size_t j = 0; j < prim.targets.size(); ++j) {
        for (const auto& [name, out] : {std::pair{"POSITION", &positions}, std::pair{"NORMAL", &normals}}) {
            const auto it = prim.targets[j].find(name);
            if (it == prim.targets[j].end()) {
                out->insert(out->end(), count, glm::vec3(0.0f));
                continue;
            }
            const std::string w = what + " targets[" + std::to_string(j) + "]." + name;
            const AccessorView v = viewAccessor(ctx, it->second, w);
            if (v.components != 3 || v.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                ctx.fail(w + " must be float VEC3");
            if (v.count != count)
                ctx.fail(w + " has " + std::to_string(v.count) + " elements, POSITION has " +
                         std::to_string(count));
            for (size_t i = 0; i < count; ++i) {
                const glm::vec3 d(v.vec(i));
                if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z))
                    ctx.fail(w + " " + std::to_string(i) + " is not a finite number");
                out->push_back(d);
            }
        }
    }
    return prim.targets.size();
}

// The morph weights a node's mesh is drawn with: the node's own, else the mesh's defaults.
std::vector<double> morphWeights(const tinygltf::Model& m, const tinygltf::Node& node) {
    if (!node.weights.empty()) return node.weights;
    if (node.mesh >= 0 && static_cast<size_t>(node.mesh) < m.meshes.size())
        return m.meshes[static_cast<size_t>(node.mesh)].weights;
    return {};
}

// A skinned primitive (glTF 2.0 3.7.3): JOINTS_0 and WEIGHTS_0 are read and checked against the skin's
// joints; with `jointMatrices` each vertex is moved by its own skinning matrix instead of the node's `world`.
struct Skinning {
    size_t jointCount = 0;
    const std::vector<glm::mat4>* jointMatrices = nullptr;  // world x inverse bind per joint; null: not moved
    std::vector<glm::uvec4>* joints = nullptr;              // out, per vertex added to the scene
    std::vector<glm::vec4>* weights = nullptr;
};

// Every vertex's 4 joints and weights (normalized: their sum is 1), checked.
void readSkinAttributes(const Context& ctx, const tinygltf::Primitive& prim, size_t count, size_t jointCount,
                        const std::string& what, std::vector<glm::uvec4>& joints,
                        std::vector<glm::vec4>& weights) {
    const auto j = prim.attributes.find("JOINTS_0"), w = prim.attributes.find("WEIGHTS_0");
    if (j == prim.attributes.end() || w == prim.attributes.end())
        ctx.fail(what + " is drawn with a skin but has no JOINTS_0 and WEIGHTS_0");
    if (prim.attributes.count("JOINTS_1") || prim.attributes.count("WEIGHTS_1"))
        ctx.warn(what + ": only the first 4 joint influences (JOINTS_0, WEIGHTS_0) are used");
    AccessorView jv = viewAccessor(ctx, j->second, what + " JOINTS_0");
    const AccessorView wv = viewAccessor(ctx, w->second, what + " WEIGHTS_0");
    if (jv.components != 4 || (jv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                               jv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))
        ctx.fail(what + ": JOINTS_0 must be unsigned byte or short VEC4");
    if (wv.components != 4 || (wv.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !wv.normalized))
        ctx.fail(what + ": WEIGHTS_0 must be float or normalized unsigned byte or short VEC4");
    for (const AccessorView* v : {static_cast<const AccessorView*>(&jv), &wv})
        if (v->count != count)
            ctx.fail(what + ": " + (v == &jv ? "JOINTS_0" : "WEIGHTS_0") + " has " +
                     std::to_string(v->count) + " elements, POSITION has " + std::to_string(count));
    jv.normalized = false;
    for (size_t i = 0; i < count; ++i) {
        glm::uvec4 ji(0u);
        glm::vec4 wi = wv.vec(i);
        float sum = 0.0f;
        for (int c = 0; c < 4; ++c) {
            if (!(wi[c] >= 0.0f) || !std::isfinite(wi[c]))
                ctx.fail(what + ": WEIGHTS_0 " + std::to_string(i) + " has " + number(wi[c]) +
                         ", not a finite number >= 0");
            const double index = jv.component(i, c);
            if (wi[c] > 0.0f && index >= static_cast<double>(jointCount))
                ctx.fail(what + ": JOINTS_0 " + std::to_string(i) + " names joint " +
                         std::to_string(static_cast<uint64_t>(index)) + ", but the skin has " +
                         std::to_string(jointCount));
            ji[c] = wi[c] > 0.0f ? static_cast<uint32_t>(index) : 0u;
            sum += wi[c];
        }
        if (!(sum > 0.0f)) ctx.fail(what + ": WEIGHTS_0 " + std::to_string(i) + " is all zero");
        joints.push_back(ji);
        weights.push_back(wi / sum);
    }
}

void loadPrimitive(const Context& ctx, const tinygltf::Primitive& prim, const glm::mat4& world,
                   const std::string& what, const std::vector<double>& weights = {},
                   const Skinning* skin = nullptr) {
    Scene& scene = ctx.scene;
    int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        ctx.warn(what + ": points and lines are not rendered");
        return;
    }
    auto attr = [&](const char* name) {
        auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
    };
    if (attr("POSITION") < 0) ctx.fail(what + " has no POSITION attribute");
    const AccessorView pos = viewAccessor(ctx, attr("POSITION"), what + " POSITION");
    if (pos.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || pos.components != 3)
        ctx.fail(what + ": POSITION must be float VEC3");
    const size_t n = pos.count;
    auto optional = [&](const char* name, int comps) -> std::optional<AccessorView> {
        if (attr(name) < 0) return std::nullopt;
        AccessorView v = viewAccessor(ctx, attr(name), what + " " + name);
        if (v.components != comps)
            ctx.fail(what + ": " + name + " must have " + std::to_string(comps) + " components");
        if (v.count != n)
            ctx.fail(what + ": " + name + " has " + std::to_string(v.count) + " elements, POSITION has " +
                     std::to_string(n));
        return v;
    };
    const auto normals = optional("NORMAL", 3);
    const auto tangents = optional("TANGENT", 4);
    const auto uvs = optional("TEXCOORD_0", 2);

    int material = prim.material;
    if (material < 0 || static_cast<size_t>(material) >= ctx.model.materials.size()) {
        if (material >= 0)
            ctx.fail(what + " refers to material " + std::to_string(material) + ", which does not exist");
        material = -1;  // resolved to the default material below
    }

    std::vector<Vertex> verts(n);
    for (size_t i = 0; i < n; ++i) {
        Vertex& v = verts[i];
        v.position = glm::vec3(pos.vec(i));
        if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) || !std::isfinite(v.position.z))
            ctx.fail(what + ": POSITION " + std::to_string(i) + " is not a finite number");
        v.normal = normals ? glm::vec3(normals->vec(i)) : glm::vec3(0, 1, 0);
        v.tangent = tangents ? tangents->vec(i) : glm::vec4(1, 0, 0, 1);
        v.uv = uvs ? glm::vec2(uvs->vec(i)) : glm::vec2(0.0f);
    }
    if (!prim.targets.empty()) {  // morph targets, weighted, before the node's transform
        std::vector<glm::vec3> dp, dn;
        const size_t targets = readMorphTargets(ctx, prim, n, what, dp, dn);
        for (size_t j = 0; j < targets && j < weights.size(); ++j)
            for (size_t i = 0; i < n; ++i) {
                verts[i].position += static_cast<float>(weights[j]) * dp[j * n + i];
                verts[i].normal += static_cast<float>(weights[j]) * dn[j * n + i];
            }
        if (normals)
            for (Vertex& v : verts)
                if (glm::length(v.normal) > 0.0f) v.normal = glm::normalize(v.normal);
    }

    std::vector<uint32_t> idx;
    if (prim.indices >= 0) {
        const AccessorView iv = viewAccessor(ctx, prim.indices, what + " indices");
        if (iv.components != 1 || (iv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                   iv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                   iv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            ctx.fail(what + ": indices must be unsigned byte, short or int scalars");
        AccessorView raw = iv;
        raw.normalized = false;
        idx.resize(iv.count);
        for (size_t i = 0; i < iv.count; ++i) {
            const double value = raw.component(i, 0);
            if (value >= static_cast<double>(n))
                ctx.fail(what + ": index " + std::to_string(static_cast<uint64_t>(value)) + " at position " +
                         std::to_string(i) + " is out of range (" + std::to_string(n) + " vertices)");
            idx[i] = static_cast<uint32_t>(value);
        }
    } else {
        idx.resize(n);
        for (size_t i = 0; i < n; ++i) idx[i] = static_cast<uint32_t>(i);
    }
    std::vector<glm::uvec4> vertexJoints;
    std::vector<glm::vec4> vertexWeights;
    if (skin) readSkinAttributes(ctx, prim, n, skin->jointCount, what, vertexJoints, vertexWeights);
    if (mode != TINYGLTF_MODE_TRIANGLES) {  // strips and fans to a list
        std::vector<uint32_t> list;
        for (size_t i = 2; i < idx.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                if (i % 2 == 0)
                    list.insert(list.end(), {idx[i - 2], idx[i - 1], idx[i]});
                else
                    list.insert(list.end(), {idx[i - 1], idx[i - 2], idx[i]});
            } else {
                list.insert(list.end(), {idx[0], idx[i - 1], idx[i]});
            }
        }
        idx = std::move(list);
    }
    idx.resize(idx.size() - idx.size() % 3);
    if (idx.empty()) return;

    // To world space (a skinned vertex by its own skinning matrix, the node's transform ignored, as the
    // specification has it); a mirroring transform flips the winding so front faces stay front faces.
    const bool skinned = skin && skin->jointMatrices;
    const auto vertexWorld = [&](size_t i) {
        return skinned ? skinMatrix(*skin->jointMatrices, vertexJoints[i], vertexWeights[i]) : world;
    };
    const bool mirrored = !verts.empty() && glm::determinant(glm::mat3(vertexWorld(0))) < 0.0f;
    const glm::mat3 nodeNormals = glm::inverseTranspose(glm::mat3(world));
    for (size_t i = 0; i < n; ++i) {
        Vertex& v = verts[i];
        const glm::mat4 m = vertexWorld(i);
        v.position = glm::vec3(m * glm::vec4(v.position, 1.0f));
        if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) || !std::isfinite(v.position.z))
            ctx.fail(what + ": POSITION " + std::to_string(i) + " is not finite once transformed");
        if (normals) {
            const glm::vec3 nn = (skinned ? glm::inverseTranspose(glm::mat3(m)) : nodeNormals) * v.normal;
            v.normal = glm::length(nn) > 0.0f ? glm::normalize(nn) : glm::vec3(0, 1, 0);
        }
        if (tangents) {
            const glm::vec3 t = glm::mat3(m) * glm::vec3(v.tangent);
            v.tangent = glm::vec4(glm::length(t) > 0.0f ? glm::normalize(t) : glm::vec3(1, 0, 0),
                                  (v.tangent.w < 0.0f ? -1.0f : 1.0f) * (mirrored ? -1.0f : 1.0f));
        }
    }
    if (mirrored)
        for (size_t t = 0; t < idx.size(); t += 3) std::swap(idx[t + 1], idx[t + 2]);
    std::vector<uint32_t> origin(n);
    for (size_t i = 0; i < n; ++i) origin[i] = static_cast<uint32_t>(i);
    if (!normals) generateFlatNormals(verts, idx, origin);
    if (!tangents) generateTangents(verts, idx);

    if ((scene.indices.size() + idx.size()) / 3 > kMaxSceneTriangles ||
        scene.vertices.size() + verts.size() > UINT32_MAX / 2)
        ctx.fail(what + ": the scene has more than " + std::to_string(kMaxSceneTriangles) +
                 " triangles, the limit");
    const uint32_t base = static_cast<uint32_t>(scene.vertices.size());
    const uint32_t mat = material < 0 ? UINT32_MAX : static_cast<uint32_t>(material);
    for (Vertex& v : verts) {
        v.material = mat;
        scene.bounds.extend(v.position);
        scene.vertices.push_back(v);
    }
    for (uint32_t i : idx) scene.indices.push_back(base + i);
    if (skin && skin->joints)
        for (uint32_t o : origin) {
            skin->joints->push_back(vertexJoints[o]);
            skin->weights->push_back(vertexWeights[o]);
        }
    ++scene.primitiveCount;
}

void loadLight(const Context& ctx, size_t index, const glm::mat4& world, const std::string& node) {
    const auto& src = ctx.model.lights[index];
    const std::string path = "extensions.KHR_lights_punctual.lights[" + std::to_string(index) + "]";
    Light l;
    l.name = src.name;
    if (src.type == "directional")
        l.type = LightType::Directional;
    else if (src.type == "point")
        l.type = LightType::Point;
    else if (src.type == "spot")
        l.type = LightType::Spot;
    else
        ctx.fail(path + " has unknown type '" + src.type + "'");
    // KHR_lights_punctual's ranges.
    for (double c : src.color)
        if (!(c >= 0.0 && c <= 1.0)) ctx.fail(path + ".color has " + number(c) + ", outside 0..1");
    if (!(src.intensity >= 0.0) || !std::isfinite(src.intensity))
        ctx.fail(path + ".intensity is " + number(src.intensity) + ", not a finite number >= 0");
    if (src.range != 0.0 && (!(src.range > 0.0) || !std::isfinite(src.range)))
        ctx.fail(path + ".range is " + number(src.range) + ", not a finite number > 0");
    if (l.type == LightType::Spot) {
        const double inner = src.spot.innerConeAngle, outer = src.spot.outerConeAngle;
        if (!(inner >= 0.0 && inner < outer && outer <= 0.5 * 3.14159265358979323846 + 1e-9))
            ctx.fail(path + ".spot needs 0 <= innerConeAngle < outerConeAngle <= pi/2 (inner " +
                     number(inner) + ", outer " + number(outer) + ")");
    }
    if (src.color.size() == 3) l.color = glm::vec3(src.color[0], src.color[1], src.color[2]);
    l.intensity = static_cast<float>(src.intensity);
    l.range = static_cast<float>(src.range);
    l.innerConeAngle = static_cast<float>(src.spot.innerConeAngle);
    l.outerConeAngle = static_cast<float>(src.spot.outerConeAngle);
    l.position = glm::vec3(world[3]);
    const glm::vec3 d = glm::vec3(world * glm::vec4(0, 0, -1, 0));
    if (!(glm::length(d) > 1e-12f) || !std::isfinite(glm::length(d)))
        ctx.fail(node + ": its transform leaves light '" + src.name +
                 "' without a direction (a zero scale?)");
    l.direction = glm::normalize(d);
    ctx.scene.lights.push_back(l);
}

void loadCamera(const Context& ctx, size_t index, const glm::mat4& world, const std::string& nodeName,
                const std::string& node) {
    const auto& src = ctx.model.cameras[index];
    const std::string path = "cameras[" + std::to_string(index) + "]";
    if (src.type != "perspective") {
        ctx.warn("camera '" + src.name + "' is orthographic, which is not supported; skipped");
        return;
    }
    Camera c;
    c.name = !src.name.empty() ? src.name : !nodeName.empty() ? nodeName : "camera " + std::to_string(index);
    c.position = glm::vec3(world[3]);
    glm::mat3 rot(world);
    for (int i = 0; i < 3; ++i) {
        if (!(glm::length(rot[i]) > 1e-12f))
            ctx.fail(node + ": its transform leaves camera '" + c.name +
                     "' without an orientation (a zero scale?)");
        rot[i] = glm::normalize(rot[i]);
    }
    c.orientation = glm::quat_cast(rot);
    c.yfov = static_cast<float>(src.perspective.yfov);
    c.aspectRatio = static_cast<float>(src.perspective.aspectRatio);
    c.znear = static_cast<float>(src.perspective.znear);
    c.zfar = static_cast<float>(src.perspective.zfar);
    // The glTF camera schema's ranges (yfov below pi too, or nothing is in view).
    const auto& pp = src.perspective;
    if (!(pp.yfov > 0.0 && pp.yfov < 3.14159265358979323846))
        ctx.fail(path + ".perspective.yfov is " + number(pp.yfov) + ", not in (0, pi)");
    if (!(pp.znear > 0.0) || !std::isfinite(pp.znear))
        ctx.fail(path + ".perspective.znear is " + number(pp.znear) + ", not a finite number > 0");
    if (pp.zfar != 0.0 && (!(pp.zfar > pp.znear) || !std::isfinite(pp.zfar)))
        ctx.fail(path + ".perspective.zfar is " + number(pp.zfar) + ", not a finite number > znear");
    if (pp.aspectRatio != 0.0 && (!(pp.aspectRatio > 0.0) || !std::isfinite(pp.aspectRatio)))
        ctx.fail(path + ".perspective.aspectRatio is " + number(pp.aspectRatio) +
                 ", not a finite number > 0");
    ctx.scene.cameras.push_back(c);
}

std::string nodeName(const tinygltf::Model& m, size_t i) {
    const std::string& n = m.nodes[i].name;
    return "nodes[" + std::to_string(i) + "]" + (n.empty() ? "" : " ('" + n + "')");
}

// The glTF node graph must be disjoint strict trees: each node has at most one parent, and no cycles.
// Returns each node's parent (SIZE_MAX for roots); fails naming the nodes otherwise.
std::vector<size_t> checkNodeTrees(const Context& ctx) {
    const auto& nodes = ctx.model.nodes;
    constexpr size_t kNone = std::numeric_limits<size_t>::max();
    if (nodes.size() > kMaxNodes)
        ctx.fail("has " + std::to_string(nodes.size()) + " nodes, over the limit of " +
                 std::to_string(kMaxNodes));
    std::vector<size_t> parent(nodes.size(), kNone);
    for (size_t i = 0; i < nodes.size(); ++i)
        for (int c : nodes[i].children) {
            if (c < 0 || static_cast<size_t>(c) >= nodes.size())
                ctx.fail(nodeName(ctx.model, i) + ".children lists node " + std::to_string(c) +
                         ", which does not exist");
            const size_t child = static_cast<size_t>(c);
            if (parent[child] != kNone)
                ctx.fail(nodeName(ctx.model, child) + " has two parents, " +
                         nodeName(ctx.model, parent[child]) + " and " + nodeName(ctx.model, i) +
                         " (glTF nodes form disjoint trees)");
            parent[child] = i;
        }
    // With one parent each, a node not below a root is on a cycle (or below one).
    std::vector<std::vector<size_t>> children(nodes.size());
    std::vector<size_t> stack;
    for (size_t i = 0; i < nodes.size(); ++i)
        if (parent[i] == kNone) stack.push_back(i);
    size_t reached = 0;
    std::vector<bool> seen(nodes.size(), false);
    while (!stack.empty()) {
        const size_t n = stack.back();
        stack.pop_back();
        seen[n] = true;
        ++reached;
        for (int c : nodes[n].children) stack.push_back(static_cast<size_t>(c));
    }
    if (reached != nodes.size())
        for (size_t i = 0; i < nodes.size(); ++i)
            if (!seen[i]) ctx.fail(nodeName(ctx.model, i) + " is part of a cycle (glTF nodes form trees)");
    return parent;
}

// Every node's world transform from the model's own (as posed at load) transforms, parents first, without
// recursion.
std::vector<glm::mat4> modelWorlds(const tinygltf::Model& m, const std::vector<size_t>& parent) {
    constexpr size_t kNone = std::numeric_limits<size_t>::max();
    std::vector<glm::mat4> world(m.nodes.size(), glm::mat4(1.0f));
    std::vector<char> done(m.nodes.size(), 0);
    std::vector<size_t> chain;
    for (size_t i = 0; i < m.nodes.size(); ++i) {
        for (size_t a = i; a != kNone && !done[a]; a = parent[a]) chain.push_back(a);
        while (!chain.empty()) {  // the highest ancestor not done first
            const size_t a = chain.back();
            chain.pop_back();
            world[a] = (parent[a] != kNone ? world[parent[a]] : glm::mat4(1.0f)) * localTransform(m.nodes[a]);
            done[a] = 1;
        }
    }
    return world;
}

// The file's skins (glTF 2.0 5.28), checked: joints that exist, each once; inverse bind matrices as float
// MAT4, one per joint at least, finite (identity where there are none).
std::vector<AnimationRig::Skin> loadSkins(const Context& ctx) {
    const auto& m = ctx.model;
    std::vector<AnimationRig::Skin> skins;
    for (size_t s = 0; s < m.skins.size(); ++s) {
        const auto& src = m.skins[s];
        const std::string path = "skins[" + std::to_string(s) + "]";
        AnimationRig::Skin skin;
        if (src.joints.empty()) ctx.fail(path + " has no joints");
        std::set<size_t> seen;
        for (int j : src.joints) {
            if (j < 0 || static_cast<size_t>(j) >= m.nodes.size())
                ctx.fail(path + ".joints lists node " + std::to_string(j) + ", which does not exist");
            if (!seen.insert(static_cast<size_t>(j)).second)
                ctx.fail(path + ".joints lists " + nodeName(m, static_cast<size_t>(j)) + " twice");
            skin.joints.push_back(static_cast<size_t>(j));
        }
        if (src.skeleton >= 0 && static_cast<size_t>(src.skeleton) >= m.nodes.size())
            ctx.fail(path + ".skeleton is node " + std::to_string(src.skeleton) + ", which does not exist");
        skin.inverseBind.assign(skin.joints.size(), glm::mat4(1.0f));
        if (src.inverseBindMatrices >= 0) {
            const std::string what = path + ".inverseBindMatrices";
            const AccessorView v = viewAccessor(ctx, src.inverseBindMatrices, what);
            if (v.components != 16 || v.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                ctx.fail(what + " must be float MAT4");
            if (v.count < skin.joints.size())
                ctx.fail(what + " has " + std::to_string(v.count) + " matrices for " +
                         std::to_string(skin.joints.size()) + " joints");
            for (size_t j = 0; j < skin.joints.size(); ++j) {
                for (int c = 0; c < 16; ++c)
                    skin.inverseBind[j][c / 4][c % 4] = static_cast<float>(v.component(j, c));
                if (!finite(skin.inverseBind[j])) ctx.fail(what + " " + std::to_string(j) + " is not finite");
            }
        }
        skins.push_back(std::move(skin));
    }
    return skins;
}

// Loads what the trees below `roots` hold, depth-first without recursion (any depth that fits in memory).
// Skinned meshes are posed by `skins` from the nodes' `worlds`.
void loadNodes(const Context& ctx, const std::vector<size_t>& roots,
               const std::vector<AnimationRig::Skin>& skins, const std::vector<glm::mat4>& worlds) {
    const auto& m = ctx.model;
    struct Pending {
        size_t node;
        glm::mat4 parentWorld;
    };
    std::vector<Pending> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::mat4(1.0f)});
    while (!stack.empty()) {
        const Pending p = stack.back();
        stack.pop_back();
        const auto& node = m.nodes[p.node];
        const std::string name = nodeName(m, p.node);
        const glm::mat4 world = p.parentWorld * localTransform(node);
        if (!finite(world)) ctx.fail(name + ": its transform (composed with its parents') is not finite");
        AnimationRig& rig = ctx.scene.rig;
        const bool animated = !rig.empty() && rig.nodes[p.node].animated;
        if (!rig.empty()) rig.order.push_back(p.node);
        if (node.mesh >= 0) {
            if (static_cast<size_t>(node.mesh) >= m.meshes.size())
                ctx.fail(name + " refers to mesh " + std::to_string(node.mesh) + ", which does not exist");
            const auto& mesh = m.meshes[static_cast<size_t>(node.mesh)];
            // A skinned mesh moves with its joints, not its node.
            if (node.skin >= 0 && static_cast<size_t>(node.skin) >= skins.size())
                ctx.fail(name + " refers to skin " + std::to_string(node.skin) + ", which does not exist");
            const AnimationRig::Skin* skin =
                node.skin >= 0 ? &skins[static_cast<size_t>(node.skin)] : nullptr;
            std::vector<glm::mat4> joints;
            if (skin) {
                joints = jointMatrices(*skin, worlds);
                for (const auto& j : joints)
                    if (!finite(j))
                        ctx.fail(name + ": a joint of its skin has a transform that is not finite");
            }
            const bool moves =
                skin ? !rig.empty() && std::any_of(skin->joints.begin(), skin->joints.end(),
                                                   [&](size_t j) { return rig.nodes[j].animated; })
                     : animated;
            for (size_t i = 0; i < mesh.primitives.size(); ++i) {
                const std::string what =
                    "meshes[" + std::to_string(node.mesh) + "].primitives[" + std::to_string(i) + "]";
                const size_t first = ctx.scene.vertices.size();
                const Skinning posed{skin ? skin->joints.size() : 0, &joints, nullptr, nullptr};
                loadPrimitive(ctx, mesh.primitives[i], world, what, morphWeights(m, node),
                              skin ? &posed : nullptr);
                if (!moves) continue;
                // The same primitive in the node's own space (a skinned one: its bind space), unmorphed,
                // which poseScene morphs and moves to the node's world (or skins).
                Scene local;
                const Context localCtx{ctx.model, ctx.file, local};
                const size_t skinFirst = rig.skinJoints.size();
                const Skinning bind{posed.jointCount, nullptr, &rig.skinJoints, &rig.skinWeights};
                loadPrimitive(localCtx, mesh.primitives[i], glm::mat4(1.0f), what, {},
                              skin ? &bind : nullptr);
                const size_t count = ctx.scene.vertices.size() - first;
                if (local.vertices.size() != count)
                    ctx.fail(what +
                             ": its vertices differ between the node's space and the world (a mirroring "
                             "transform on an animated mesh without normals)");
                AnimationRig::Attached attached{p.node, first, count};
                attached.skin = skin ? node.skin : -1;
                attached.skinFirst = skinFirst;
                attached.mirroredAtLoad = attached.mirroredNow =
                    !skin && glm::determinant(glm::mat3(world)) < 0.0f;
                const auto& prim = mesh.primitives[i];
                if (!prim.targets.empty()) {
                    const size_t accessorCount =
                        viewAccessor(ctx, prim.attributes.at("POSITION"), what).count;
                    if (accessorCount != count) {
                        ctx.warn(what + ": morph targets on a primitive without NORMAL do not animate");
                    } else {
                        attached.morphFirst = rig.morphPositions.size();
                        attached.morphTargets =
                            readMorphTargets(ctx, prim, count, what, rig.morphPositions, rig.morphNormals);
                    }
                }
                rig.meshes.push_back(attached);
                rig.localVertices.insert(rig.localVertices.end(), local.vertices.begin(),
                                         local.vertices.end());
            }
        }
        if (node.camera >= 0) {
            if (static_cast<size_t>(node.camera) >= m.cameras.size())
                ctx.fail(name + " refers to camera " + std::to_string(node.camera) +
                         ", which does not exist");
            const size_t before = ctx.scene.cameras.size();
            loadCamera(ctx, static_cast<size_t>(node.camera), world, node.name, name);
            if (animated && ctx.scene.cameras.size() > before) rig.cameras.push_back({p.node, before, 1});
        }
        if (auto it = node.extensions.find("KHR_lights_punctual"); it != node.extensions.end()) {
            const auto& v = it->second.Get("light");
            const auto light =
                v.IsNumber() || v.IsInt() ? indexOf(v.GetNumberAsDouble(), m.lights.size()) : std::nullopt;
            if (!light)
                ctx.fail(name + ".extensions.KHR_lights_punctual.light is not the index of a light (" +
                         std::to_string(m.lights.size()) + " lights)");
            if (animated) rig.lights.push_back({p.node, ctx.scene.lights.size(), 1});
            loadLight(ctx, *light, world, name);
        }
        for (auto c = node.children.rbegin(); c != node.children.rend(); ++c)
            stack.push_back({static_cast<size_t>(*c), world});
    }
}

// ---- animations (glTF 2.0, 3.11) -------------------------------------------------------------------------
// Checks every animation (a malformed one is an error at load, whatever the time), keeps its channels in the
// scene's rig and, with a time, poses the nodes they target by writing their translation, rotation and scale
// into the model.
void poseAnimations(const Context& ctx, tinygltf::Model& model, const std::optional<double>& time) {
    using Interpolation = AnimationRig::Interpolation;
    auto& channels = ctx.scene.rig.channels;
    double duration = 0.0;
    for (size_t ai = 0; ai < model.animations.size(); ++ai) {
        const auto& anim = model.animations[ai];
        const std::string an = "animations[" + std::to_string(ai) + "]";
        double animDuration = 0.0;
        for (size_t ci = 0; ci < anim.channels.size(); ++ci) {
            const auto& ch = anim.channels[ci];
            const std::string cp = an + ".channels[" + std::to_string(ci) + "]";
            if (ch.sampler < 0 || static_cast<size_t>(ch.sampler) >= anim.samplers.size())
                ctx.fail(cp + ".sampler " + std::to_string(ch.sampler) + " does not exist");
            if (ch.target_node < 0 || static_cast<size_t>(ch.target_node) >= model.nodes.size())
                ctx.fail(cp + ".target.node " + std::to_string(ch.target_node) + " does not exist");
            const size_t node = static_cast<size_t>(ch.target_node);
            int path = -1;
            if (ch.target_path == "translation")
                path = 0;
            else if (ch.target_path == "rotation")
                path = 1;
            else if (ch.target_path == "scale")
                path = 2;
            else if (ch.target_path == "weights")
                path = 3;
            else {
                ctx.fail(cp + ".target.path '" + ch.target_path +
                         "' is not translation, rotation, scale or weights");
            }
            if (model.nodes[node].matrix.size() == 16)
                ctx.fail(cp + " animates " + nodeName(model, node) +
                         ", which has a matrix (animated nodes take TRS)");
            const auto& smp = anim.samplers[static_cast<size_t>(ch.sampler)];
            const std::string sp = an + ".samplers[" + std::to_string(ch.sampler) + "]";
            Interpolation interp = Interpolation::Linear;
            if (smp.interpolation == "STEP")
                interp = Interpolation::Step;
            else if (smp.interpolation == "CUBICSPLINE")
                interp = Interpolation::CubicSpline;
            else if (!smp.interpolation.empty() && smp.interpolation != "LINEAR")
                ctx.fail(sp + ".interpolation '" + smp.interpolation +
                         "' is not LINEAR, STEP or CUBICSPLINE");
            const AccessorView in = viewAccessor(ctx, smp.input, sp + ".input");
            if (in.components != 1 || in.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                ctx.fail(sp + ".input is not a SCALAR float accessor of key times");
            if (in.count == 0) ctx.fail(sp + ".input has no keys");
            for (size_t k = 0; k < in.count; ++k) {
                const double tk = in.component(k, 0);
                if (!std::isfinite(tk) || tk < 0.0)
                    ctx.fail(sp + ".input key " + std::to_string(k) + " is " + number(tk) +
                             ", not a finite time >= 0");
                if (k > 0 && tk <= in.component(k - 1, 0))
                    ctx.fail(sp + ".input times do not increase (key " + std::to_string(k) + ": " +
                             number(tk) + " after " + number(in.component(k - 1, 0)) + ")");
            }
            duration = std::max(duration, in.component(in.count - 1, 0));
            animDuration = std::max(animDuration, in.component(in.count - 1, 0));
            const AccessorView out = viewAccessor(ctx, smp.output, sp + ".output");
            const int want = path == 1 ? 4 : path == 3 ? 1 : 3;
            if (out.components != want)
                ctx.fail(sp + ".output is not a " +
                         (want == 4   ? "VEC4"
                          : want == 1 ? "SCALAR"
                                      : "VEC3") +
                         " accessor (" + ch.target_path + ")");
            // Rotations and weights may also be normalized integers (3.11.2); everything else is float.
            if (out.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
                (path == 0 || path == 2 || !out.normalized))
                ctx.fail(sp + ".output of " + ch.target_path + " is not float" +
                         (path == 0 || path == 2 ? "" : " or a normalized integer"));
            // Weights: one value per morph target of the node's mesh per key.
            size_t width = 1;
            if (path == 3) {
                const int mesh = model.nodes[node].mesh;
                width = mesh >= 0 && static_cast<size_t>(mesh) < model.meshes.size() &&
                                !model.meshes[static_cast<size_t>(mesh)].primitives.empty()
                            ? model.meshes[static_cast<size_t>(mesh)].primitives[0].targets.size()
                            : 0;
                if (width == 0)
                    ctx.fail(cp + " animates the morph weights of " + nodeName(model, node) +
                             ", whose mesh has no morph targets");
            }
            const bool cubic = interp == Interpolation::CubicSpline;
            const size_t expected = (cubic ? 3 * in.count : in.count) * width;
            if (out.count != expected)
                ctx.fail(sp + ".output has " + std::to_string(out.count) + " values, expected " +
                         std::to_string(expected) + " (" + std::to_string(in.count) + " keys" +
                         (cubic ? " x 3: in-tangent, value, out-tangent" : "") +
                         (path == 3 ? " x " + std::to_string(width) + " morph targets" : "") + ")");
            for (size_t k = 0; k < out.count; ++k)
                for (int c = 0; c < want; ++c)
                    if (!std::isfinite(out.component(k, c)))
                        ctx.fail(sp + ".output value " + std::to_string(k) + " is not finite");
            AnimationRig::Channel c;
            c.node = node;
            c.path = static_cast<AnimationRig::Path>(path);
            c.interpolation = interp;
            for (size_t k = 0; k < in.count; ++k) c.times.push_back(static_cast<float>(in.component(k, 0)));
            if (path == 3) {
                c.width = width;
                for (size_t k = 0; k < out.count; ++k)
                    c.scalars.push_back(static_cast<float>(out.component(k, 0)));
            } else {
                for (size_t k = 0; k < out.count; ++k) c.values.push_back(out.vec(k));
            }
            channels.push_back(std::move(c));
        }
        ctx.scene.animations.push_back({anim.name.empty() ? an : anim.name, animDuration});
    }
    ctx.scene.animationCount = model.animations.size();
    ctx.scene.animationDuration = duration;
    if (!time) return;
    for (const auto& c : channels) {
        if (c.path == AnimationRig::Path::Weights) {
            const std::vector<float> w = sampleWeights(c, *time);
            model.nodes[c.node].weights.assign(w.begin(), w.end());
            continue;
        }
        const glm::vec4 v = sampleChannel(c, *time);
        auto& n = model.nodes[c.node];
        if (c.path == AnimationRig::Path::Translation) n.translation = {v.x, v.y, v.z};
        if (c.path == AnimationRig::Path::Rotation) n.rotation = {v.x, v.y, v.z, v.w};
        if (c.path == AnimationRig::Path::Scale) n.scale = {v.x, v.y, v.z};
    }
}

// The rig's nodes: their own transforms (as posed at load), parents, and which of them move.
void rigNodes(const Context& ctx, const std::vector<size_t>& parent) {
    AnimationRig& rig = ctx.scene.rig;
    if (rig.empty()) return;
    const auto& nodes = ctx.model.nodes;
    rig.nodes.resize(nodes.size());
    std::vector<bool> target(nodes.size(), false);
    for (const auto& c : rig.channels) target[c.node] = true;
    for (size_t i = 0; i < nodes.size(); ++i) {
        auto& r = rig.nodes[i];
        const auto& n = nodes[i];
        r.parent = parent[i] == std::numeric_limits<size_t>::max() ? -1 : static_cast<int>(parent[i]);
        r.hasMatrix = n.matrix.size() == 16;
        if (r.hasMatrix) r.matrix = localTransform(n);
        if (n.translation.size() == 3)
            r.translation = glm::vec3(n.translation[0], n.translation[1], n.translation[2]);
        if (n.rotation.size() == 4)
            r.rotation = glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                                   static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2]));
        if (n.scale.size() == 3) r.scale = glm::vec3(n.scale[0], n.scale[1], n.scale[2]);
        for (double w : morphWeights(ctx.model, n)) r.weights.push_back(static_cast<float>(w));
        // Animated when it or an ancestor is a channel's target (parent chains are finite: checked trees).
        for (size_t a = i; a != std::numeric_limits<size_t>::max(); a = parent[a])
            if (target[a]) {
                r.animated = true;
                break;
            }
    }
}

}  // namespace

namespace {
Scene buildScene(tinygltf::Model& model, const std::string& name, const std::string& warn,
                 const std::filesystem::path& file, const LoadOptions& options);

[[noreturn]] void parseFailed(const std::string& name, const std::string& err) {
    std::string reason = err.empty() ? "cannot be parsed" : err;
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    while (!reason.empty() && reason.back() == ' ') reason.pop_back();
    throw SceneError(name + ": " + reason);
}
}  // namespace

Scene loadScene(const std::filesystem::path& file, const LoadOptions& options) {
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw SceneError(name + ": no such file");
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(decodeImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string ext = file.extension().string();
    bool ok = false;
    if (ext == ".glb" || ext == ".GLB")
        ok = loader.LoadBinaryFromFile(&model, &err, &warn, name);
    else if (ext == ".gltf" || ext == ".GLTF")
        ok = loader.LoadASCIIFromFile(&model, &err, &warn, name);
    else
        throw SceneError(name + ": not a glTF file (expected .gltf or .glb)");
    if (!ok) parseFailed(name, err);
    return buildScene(model, name, warn, file, options);
}

Scene loadSceneFromMemory(const std::string& name, const unsigned char* bytes, std::size_t size,
                          const std::filesystem::path& baseDir, const LoadOptions& options) {
    if (size > std::numeric_limits<unsigned int>::max()) throw SceneError(name + ": larger than 4 GiB");
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(decodeImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool binary = size >= 4 && std::memcmp(bytes, "glTF", 4) == 0;
    const bool ok =
        binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes, static_cast<unsigned int>(size),
                                             baseDir.string())
               : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes),
                                            static_cast<unsigned int>(size), baseDir.string());
    if (!ok) parseFailed(name, err);
    return buildScene(model, name, warn, baseDir / name, options);
}

namespace {
Scene buildScene(tinygltf::Model& model, const std::string& name, const std::string& warn,
                 const std::filesystem::path& file, const LoadOptions& options) {
    Scene scene;
    scene.path = file;
    Context ctx{model, name, scene};
    if (!warn.empty()) {
        std::istringstream lines(warn);
        for (std::string line; std::getline(lines, line);)
            if (!line.empty()) ctx.warn(line);
    }
    for (const auto& req : model.extensionsRequired)
        if (std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), req) ==
            kSupportedExtensions.end())
            ctx.fail("requires extension " + req + ", which is not supported");

    loadMaterials(ctx);
    const std::vector<size_t> parent = checkNodeTrees(ctx);
    poseAnimations(ctx, model, options.time);
    rigNodes(ctx, parent);
    constexpr size_t kNone = std::numeric_limits<size_t>::max();
    std::vector<size_t> roots;
    if (!model.scenes.empty()) {
        const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (static_cast<size_t>(s) >= model.scenes.size())
            ctx.fail("default scene " + std::to_string(s) + " does not exist");
        std::set<size_t> listed;
        for (int r : model.scenes[static_cast<size_t>(s)].nodes) {
            const std::string path = "scenes[" + std::to_string(s) + "].nodes";
            if (r < 0 || static_cast<size_t>(r) >= model.nodes.size())
                ctx.fail(path + " lists node " + std::to_string(r) + ", which does not exist");
            const size_t root = static_cast<size_t>(r);
            if (parent[root] != kNone)
                ctx.fail(path + " lists " + nodeName(model, root) + ", which is a child of " +
                         nodeName(model, parent[root]) + " (a scene lists root nodes)");
            if (!listed.insert(root).second) ctx.fail(path + " lists " + nodeName(model, root) + " twice");
            roots.push_back(root);
        }
    } else {  // no scene: every node that is nobody's child
        for (size_t i = 0; i < model.nodes.size(); ++i)
            if (parent[i] == kNone) roots.push_back(i);
    }
    const std::vector<AnimationRig::Skin> skins = loadSkins(ctx);
    if (!scene.rig.empty()) scene.rig.skins = skins;
    loadNodes(ctx, roots, skins, modelWorlds(model, parent));
    if (scene.indices.empty()) ctx.fail("contains no triangles");
    extendBoundsOverAnimation(scene);

    // Primitives without a material get the glTF default material (appended last).
    const bool needsDefault = std::any_of(scene.vertices.begin(), scene.vertices.end(),
                                          [](const Vertex& v) { return v.material == UINT32_MAX; });
    if (needsDefault || scene.materials.empty()) {
        Material def;
        def.name = "default";
        scene.materials.push_back(def);
        const uint32_t id = static_cast<uint32_t>(scene.materials.size() - 1);
        for (Vertex& v : scene.vertices)
            if (v.material == UINT32_MAX) v.material = id;
    }

    scene.images.resize(model.images.size());
    for (size_t i = 0; i < model.images.size(); ++i) {
        auto& src = model.images[i];
        Image& dst = scene.images[i];
        dst.name = src.uri.empty() ? src.name : src.uri;
        if (src.image.empty()) continue;
        dst.width = src.width;
        dst.height = src.height;
        dst.rgba = std::move(src.image);
    }
    return scene;
}
}  // namespace

}  // namespace svogi::scene
