// libFuzzer target for the scene loader (glTF JSON and GLB, with embedded buffers and images). A clean
// SceneError is the expected answer to a bad file; any other exception, a sanitizer report, a crash or a
// hang is a finding. Every finding is kept in tests/fuzz/regressions/ and replayed by the `fuzz_regressions`
// test.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "scene/Scene.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    spdlog::set_level(spdlog::level::off);  // warnings for every odd input would drown the fuzzer's output
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // External URIs resolve in an empty folder: the fuzzer explores the file, not the disk.
    static const std::filesystem::path empty = [] {
        auto p = std::filesystem::temp_directory_path() / "svogi-fuzz-empty";
        std::filesystem::create_directories(p);
        return p;
    }();
    try {
        svogi::scene::Scene s = svogi::scene::loadSceneFromMemory("input", data, size, empty);
        if (s.indices.empty() || s.indices.size() % 3 != 0) std::abort();  // the loader promises triangles
        for (std::uint32_t i : s.indices)
            if (i >= s.vertices.size()) std::abort();
        // The animation rig indexes the scene: every range inside it, then posed at a few times (the
        // sanitizers watch poseScene's reads and writes).
        std::size_t local = 0;
        for (const auto& m : s.rig.meshes) {
            if (m.first + m.count > s.vertices.size() || m.node >= s.rig.nodes.size()) std::abort();
            if (m.skin >= 0) {  // a skinned mesh: its skin, its vertices' joints inside the skin
                if (static_cast<std::size_t>(m.skin) >= s.rig.skins.size() ||
                    m.skinFirst + m.count > s.rig.skinJoints.size() ||
                    s.rig.skinWeights.size() != s.rig.skinJoints.size())
                    std::abort();
                const auto& skin = s.rig.skins[static_cast<std::size_t>(m.skin)];
                if (skin.inverseBind.size() != skin.joints.size()) std::abort();
                for (std::size_t k = 0; k < m.count; ++k)
                    for (int c = 0; c < 4; ++c)
                        if (s.rig.skinJoints[m.skinFirst + k][c] >= skin.joints.size()) std::abort();
                for (std::size_t j : skin.joints)
                    if (j >= s.rig.nodes.size()) std::abort();
            }
            if (m.morphFirst + m.morphTargets * m.count > s.rig.morphPositions.size()) std::abort();
            local += m.count;
        }
        if (local != s.rig.localVertices.size()) std::abort();
        for (const auto& l : s.rig.lights)
            if (l.first >= s.lights.size() || l.node >= s.rig.nodes.size()) std::abort();
        for (const auto& c : s.rig.cameras)
            if (c.first >= s.cameras.size() || c.node >= s.rig.nodes.size()) std::abort();
        for (double t : {0.0, 0.37 * s.animationDuration, s.animationDuration + 1.0})
            svogi::scene::poseScene(s, t);
    } catch (const svogi::scene::SceneError&) {
    }
    return 0;
}
