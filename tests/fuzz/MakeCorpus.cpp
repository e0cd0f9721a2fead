// Writes the fuzzer's seed corpus: every scene of assets/scenes as self-contained glTF (buffers as data
// URIs) and as GLB, so that each seed is one file the fuzzer can mutate.
#include <tiny_gltf.h>

#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s ASSETS_SCENES_DIR OUT_DIR\n", argv[0]);
        return 2;
    }
    const std::filesystem::path in = argv[1], out = argv[2];
    std::filesystem::create_directories(out);
    int written = 0;
    for (const auto& e : std::filesystem::directory_iterator(in)) {
        if (e.path().extension() != ".gltf") continue;
        tinygltf::TinyGLTF io;
        tinygltf::Model model;
        std::string err, warn;
        if (!io.LoadASCIIFromFile(&model, &err, &warn, e.path().string())) {
            std::fprintf(stderr, "%s: %s\n", e.path().c_str(), err.c_str());
            return 1;
        }
        const std::string stem = e.path().stem().string();
        for (const bool glb : {false, true}) {
            const auto file = out / (stem + (glb ? ".glb" : ".gltf"));
            if (!io.WriteGltfSceneToFile(&model, file.string(), true, true, false, glb)) {
                std::fprintf(stderr, "%s: cannot write\n", file.c_str());
                return 1;
            }
            ++written;
        }
    }
    std::printf("%d seeds in %s\n", written, out.c_str());
    return written > 0 ? 0 : 1;
}
