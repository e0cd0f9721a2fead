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
        const svogi::scene::Scene s = svogi::scene::loadSceneFromMemory("input", data, size, empty);
        if (s.indices.empty() || s.indices.size() % 3 != 0) std::abort();  // the loader promises triangles
        for (std::uint32_t i : s.indices)
            if (i >= s.vertices.size()) std::abort();
    } catch (const svogi::scene::SceneError&) {
    }
    return 0;
}
