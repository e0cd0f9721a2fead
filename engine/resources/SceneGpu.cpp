#include "resources/SceneGpu.h"

#include <spdlog/spdlog.h>
#include <stb_image_resize.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "shared/interop.h"

namespace svogi::res {

namespace {

struct LayerBuilder {
    int size = 1;
    std::vector<std::uint8_t> pixels;  // layers of size*size RGBA8
    std::map<int, int> layerOfImage;
    bool srgb = false;

    int add(const scene::Scene& s, int image) {
        if (image < 0) return -1;
        if (auto it = layerOfImage.find(image); it != layerOfImage.end()) return it->second;
        const scene::Image& img = s.images[static_cast<size_t>(image)];
        const int layer = static_cast<int>(layerOfImage.size());
        layerOfImage[image] = layer;
        const size_t bytes = static_cast<size_t>(size) * size * 4;
        pixels.resize(pixels.size() + bytes);
        std::uint8_t* dst = pixels.data() + static_cast<size_t>(layer) * bytes;
        if (img.width == size && img.height == size) {
            std::copy(img.rgba.begin(), img.rgba.end(), dst);
        } else if (srgb) {
            stbir_resize_uint8_srgb(img.rgba.data(), img.width, img.height, 0, dst, size, size, 0, 4, 3, 0);
        } else {
            stbir_resize_uint8(img.rgba.data(), img.width, img.height, 0, dst, size, size, 0, 4);
        }
        return layer;
    }
};

std::uint32_t wrapBits(const scene::TextureRef& t) {
    return static_cast<std::uint32_t>(t.wrapS) | (static_cast<std::uint32_t>(t.wrapT) << 2);
}

int materialClass(const scene::Material& m) {
    if (m.alphaMode == scene::AlphaMode::Mask) return 2;
    return m.doubleSided ? 1 : 0;
}

}  // namespace

SceneGpu::SceneGpu(const scene::Scene& s, const SceneGpuSettings& settings) : bounds_(s.bounds), pose_(s) {
    // Texture layer size: the largest image in use, limited by the setting.
    int largest = 1;
    for (const auto& m : s.materials)
        for (const auto* t : {&m.baseColor, &m.metallicRoughness, &m.normal, &m.emissive})
            if (t->image >= 0) {
                const auto& img = s.images[static_cast<size_t>(t->image)];
                largest = std::max({largest, img.width, img.height});
            }
    int layerSize = std::min(1 << static_cast<int>(std::ceil(std::log2(largest))), settings.maxTextureSize);
    // The texture budget, checked before anything is resized or uploaded: every layer of both arrays is
    // layerSize^2 RGBA8 texels plus a third for the mipmaps. Layers shrink to fit, down to 64 px.
    std::set<int> srgbImages, linearImages;
    for (const auto& m : s.materials) {
        for (const auto* t : {&m.baseColor, &m.emissive})
            if (t->image >= 0) srgbImages.insert(t->image);
        for (const auto* t : {&m.metallicRoughness, &m.normal})
            if (t->image >= 0) linearImages.insert(t->image);
    }
    const std::size_t layers = srgbImages.size() + linearImages.size();
    auto bytesAt = [&](int size) { return layers * static_cast<std::size_t>(size) * size * 4 * 4 / 3; };
    const int wanted = layerSize;
    while (bytesAt(layerSize) > settings.textureBudgetBytes && layerSize > 64) layerSize /= 2;
    if (bytesAt(layerSize) > settings.textureBudgetBytes)
        throw std::runtime_error(s.path.string() + ": " + std::to_string(layers) + " texture layers need " +
                                 std::to_string(bytesAt(layerSize) >> 20) + " MiB even at 64 px, over the " +
                                 std::to_string(settings.textureBudgetBytes >> 20) + " MiB texture budget");
    if (layerSize < wanted)
        spdlog::warn(
            "{}: {} texture layers at {} px would need {} MiB; reduced to {} px to fit the {} MiB budget",
            s.path.string(), layers, wanted, bytesAt(wanted) >> 20, layerSize,
            settings.textureBudgetBytes >> 20);
    LayerBuilder srgb{layerSize, {}, {}, true}, linear{layerSize, {}, {}, false};

    std::vector<gpu::GpuMaterial> mats;
    for (const auto& m : s.materials) {
        gpu::GpuMaterial g{};
        g.baseColorFactor = m.baseColorFactor;
        g.emissive = m.emissiveFactor * m.emissiveStrength;
        g.metallic = m.metallic;
        g.roughness = m.roughness;
        g.alphaCutoff = m.alphaCutoff;
        g.normalScale = m.normalScale;
        g.layers = glm::ivec4(srgb.add(s, m.baseColor.image), linear.add(s, m.metallicRoughness.image),
                              linear.add(s, m.normal.image), srgb.add(s, m.emissive.image));
        const std::uint32_t wrap = wrapBits(m.baseColor) | (wrapBits(m.metallicRoughness) << 4) |
                                   (wrapBits(m.normal) << 8) | (wrapBits(m.emissive) << 12);
        g.alphaMode = static_cast<std::uint32_t>(m.alphaMode);
        g.doubleSided = m.doubleSided ? 1u : 0u;
        g.wrapBits = wrap;
        mats.push_back(g);
    }
    materials_ = gl::Buffer(mats.size() * sizeof(gpu::GpuMaterial), mats.data(), 0, "materials");

    auto upload = [&](LayerBuilder& b, GLenum format, const char* label) {
        const int layers = std::max<int>(1, static_cast<int>(b.layerOfImage.size()));
        gl::Texture t({GL_TEXTURE_2D_ARRAY, format, b.size, b.size, layers, 0}, label);
        if (!b.layerOfImage.empty())
            glTextureSubImage3D(t.id(), 0, 0, 0, 0, b.size, b.size, layers, GL_RGBA, GL_UNSIGNED_BYTE,
                                b.pixels.data());
        glGenerateTextureMipmap(t.id());
        textureBytes_ += static_cast<size_t>(b.size) * b.size * 4 * layers * 4 / 3;
        return t;
    };
    srgbArray_ = upload(srgb, GL_SRGB8_ALPHA8, "textures.srgb");
    linearArray_ = upload(linear, GL_RGBA8, "textures.linear");
    gl::SamplerDesc sd;
    sd.minFilter = GL_LINEAR_MIPMAP_LINEAR;
    sd.magFilter = GL_LINEAR;
    sd.wrap = GL_REPEAT;  // clamp and mirror are applied in the shader per texture (material wrap bits)
    sd.anisotropy = settings.anisotropy;
    materialSampler_ = gl::Sampler(sd);

    // Group the triangles by how they are drawn; the order inside each group is kept.
    std::vector<std::uint32_t> grouped[3];
    for (size_t t = 0; t < s.indices.size(); t += 3) {
        const auto& mat = s.materials[s.vertices[s.indices[t]].material];
        auto& g = grouped[materialClass(mat)];
        g.insert(g.end(), {s.indices[t], s.indices[t + 1], s.indices[t + 2]});
    }
    std::vector<std::uint32_t> indices;
    DrawRange* ranges[3] = {&opaqueSingleSided, &opaqueDoubleSided, &masked};
    for (int c = 0; c < 3; ++c) {
        ranges[c]->firstIndex = static_cast<std::uint32_t>(indices.size());
        ranges[c]->indexCount = static_cast<std::uint32_t>(grouped[c].size());
        indices.insert(indices.end(), grouped[c].begin(), grouped[c].end());
    }
    indexCount_ = static_cast<std::uint32_t>(indices.size());
    // An animated scene's vertices and lights are written again every frame it moves (updatePose).
    const GLbitfield moving = s.rig.empty() ? 0 : GL_DYNAMIC_STORAGE_BIT;
    vertices_ = gl::Buffer(s.vertices.size() * sizeof(scene::Vertex), s.vertices.data(), moving, "vertices");
    indices_ = gl::Buffer(indices.size() * sizeof(std::uint32_t), indices.data(), moving, "indices");
    if (!s.rig.empty()) {  // which triangles each animated mesh owns, for updateWinding
        std::vector<int> meshOf(s.vertices.size(), -1);
        for (std::size_t m = 0; m < s.rig.meshes.size(); ++m)
            for (std::size_t k = 0; k < s.rig.meshes[m].count; ++k)
                meshOf[s.rig.meshes[m].first + k] = static_cast<int>(m);
        meshTriangles_.resize(s.rig.meshes.size());
        meshFlipped_.assign(s.rig.meshes.size(), 0);
        for (std::size_t t = 0; t < indices.size(); t += 3)
            if (const int m = meshOf[indices[t]]; m >= 0)
                meshTriangles_[static_cast<std::size_t>(m)].push_back(static_cast<std::uint32_t>(t));
        indexCopy_ = indices;
    }

    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    vao_ = gl::VertexArray(vao);
    glVertexArrayVertexBuffer(vao, 0, vertices_.id(), 0, sizeof(scene::Vertex));
    glVertexArrayElementBuffer(vao, indices_.id());
    auto attrib = [&](GLuint loc, GLint n, GLuint offset) {
        glEnableVertexArrayAttrib(vao, loc);
        glVertexArrayAttribFormat(vao, loc, n, GL_FLOAT, GL_FALSE, offset);
        glVertexArrayAttribBinding(vao, loc, 0);
    };
    attrib(0, 3, offsetof(scene::Vertex, position));
    attrib(1, 3, offsetof(scene::Vertex, normal));
    attrib(2, 4, offsetof(scene::Vertex, tangent));
    attrib(3, 2, offsetof(scene::Vertex, uv));
    glEnableVertexArrayAttrib(vao, 4);
    glVertexArrayAttribIFormat(vao, 4, 1, GL_UNSIGNED_INT, offsetof(scene::Vertex, material));
    glVertexArrayAttribBinding(vao, 4, 0);

    const std::vector<gpu::GpuLight> lights = punctualLights(s);
    punctualLights_ = static_cast<std::uint32_t>(lights.size());
    lights_ = gl::Buffer(std::max<size_t>(1, lights.size()) * sizeof(gpu::GpuLight),
                         lights.empty() ? nullptr : lights.data(), moving, "lights");
    spdlog::info(
        "scene on GPU: {} triangles ({} culled, {} double-sided, {} alpha-masked), {} materials, "
        "texture layers {}+{} at {}px",
        triangleCount(), opaqueSingleSided.indexCount / 3, opaqueDoubleSided.indexCount / 3,
        masked.indexCount / 3, mats.size(), srgb.layerOfImage.size(), linear.layerOfImage.size(), layerSize);
}

void SceneGpu::updatePose(const scene::Scene& s) {
    if (s.rig.empty()) return;
    for (const auto& m : s.rig.meshes)
        vertices_.upload(m.first * sizeof(scene::Vertex), m.count * sizeof(scene::Vertex),
                         &s.vertices[m.first]);
    uploadLights(s);
    updateWinding(s);
}

void SceneGpu::updateWinding(const scene::Scene& s) {
    bool changed = false;
    for (std::size_t m = 0; m < meshTriangles_.size(); ++m) {
        const auto& mesh = s.rig.meshes[m];
        const char flip = mesh.mirroredNow != mesh.mirroredAtLoad;
        if (flip == meshFlipped_[m]) continue;
        for (std::uint32_t t : meshTriangles_[m]) std::swap(indexCopy_[t + 1], indexCopy_[t + 2]);
        meshFlipped_[m] = flip;
        changed = true;
    }
    // Rare (a scale channel through zero): the whole buffer, rather than a range per triangle.
    if (changed) indices_.upload(0, indexCopy_.size() * sizeof(std::uint32_t), indexCopy_.data());
}

void SceneGpu::poseOnGpu(const scene::Scene& s, double time) {
    if (s.rig.empty()) return;
    pose_.pose(s.rig, time, vertices_);
    uploadLights(s);
    updateWinding(s);
}

void SceneGpu::uploadLights(const scene::Scene& s) {
    if (!s.rig.lights.empty() && punctualLights_ > 0) {
        const std::vector<gpu::GpuLight> lights = punctualLights(s);
        lights_.upload(0, lights.size() * sizeof(gpu::GpuLight), lights.data());
    }
}

std::vector<gpu::GpuLight> SceneGpu::punctualLights(const scene::Scene& s) {
    std::vector<gpu::GpuLight> lights;
    for (const auto& l : s.lights) {
        if (l.type == scene::LightType::Directional) continue;  // the sun travels in FrameUniforms
        gpu::GpuLight g{};
        g.position = l.position;
        g.range = l.range;
        g.type = l.type == scene::LightType::Point ? gpu::kLightPoint : gpu::kLightSpot;
        g.direction = l.direction;
        g.radiant = l.color * l.intensity;
        // KHR_lights_punctual's recommended smooth cone falloff, as scale and offset on cos(angle).
        const float cosOuter = std::cos(l.outerConeAngle);
        const float cosInner = std::cos(l.innerConeAngle);
        const float scale = 1.0f / std::max(0.001f, cosInner - cosOuter);
        const bool spot = l.type == scene::LightType::Spot;
        g.spotScale = spot ? scale : 0.0f;
        g.spotOffset = spot ? -cosOuter * scale : 1.0f;
        lights.push_back(g);
    }
    return lights;
}

// The compute voxelizer reads vertices as words (shared/interop.h).
static_assert(sizeof(scene::Vertex) == gpu::kVertexWords * 4 &&
              offsetof(scene::Vertex, position) == gpu::kVertexPositionWord * 4 &&
              offsetof(scene::Vertex, normal) == gpu::kVertexNormalWord * 4 &&
              offsetof(scene::Vertex, uv) == gpu::kVertexUvWord * 4 &&
              offsetof(scene::Vertex, material) == gpu::kVertexMaterialWord * 4);

void SceneGpu::bind() const {
    glBindVertexArray(vao_.id());
    materials_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboMaterials);
    vertices_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboSceneVertices);  // the compute voxelizer's input
    indices_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboSceneIndices);
    lights_.bindBase(GL_SHADER_STORAGE_BUFFER, gpu::kSsboLights);
    srgbArray_.bind(gpu::kTexBaseColorArray);
    linearArray_.bind(gpu::kTexLinearArray);
    materialSampler_.bind(gpu::kTexBaseColorArray);
    materialSampler_.bind(gpu::kTexLinearArray);
}

void SceneGpu::draw(const DrawRange& r) const {
    if (r.indexCount == 0) return;
    glDrawElements(
        GL_TRIANGLES, static_cast<GLsizei>(r.indexCount), GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(static_cast<uintptr_t>(r.firstIndex) * sizeof(std::uint32_t)));
}

}  // namespace svogi::res
