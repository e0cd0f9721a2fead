#pragma once
// The generated suite of rooms (issue #10): Cornell-like rooms built from a seed, varying what matters to
// cone tracing: openings in the ceiling and walls, sun direction and illuminance, emissive panels and strips
// (size, strength, place), blocks (size, rotation, colour), wall colours and thicknesses, narrow gaps and
// camera heights; and sealed rooms that must stay dark inside.
//
// Seeds 1..16 are the tuning half, 17..32 the held-out half: figures for the two are reported apart
// (docs/quality.md), and nothing is tuned against the held-out one. Sealed variants are seeds 101..104.
// The generator is deterministic on every platform (its own integer random source, no <random>
// distributions), so the cached references in tests/suite/references stay valid; the manifest there holds
// each room's file hash, and the tests refuse a cache that does not match.
#include <cstdint>
#include <filesystem>
#include <string>

namespace svogi::test {

inline constexpr int kSuiteRooms = 32;
inline constexpr int kSuiteTuningRooms = 16;  // seeds 1 .. 16; the rest are held out
inline constexpr std::uint32_t kSuiteFirstSealedSeed = 101;
inline constexpr int kSuiteSealedRooms = 4;
// Rays per cone of the cached ideal cone images: at 256 their own noise put 0.02-0.04 on a room's figure
// (room-01 0.171 at 256, 0.145 at 1024; docs/quality.md, "The ideal's own noise").
inline constexpr int kSuiteIdealRaysPerCone = 1024;

inline bool isHeldOut(std::uint32_t seed) {
    return seed > static_cast<std::uint32_t>(kSuiteTuningRooms);
}

struct SuiteRoom {
    std::filesystem::path gltf;  // the written file
    std::string name;            // "room-07", "sealed-101"
    std::string description;     // one line: lighting, openings, blocks, camera
    std::uint64_t hash = 0;      // FNV-1a of the .gltf and .bin bytes
};

// Writes room `seed` (1 .. kSuiteRooms) into `dir` with one camera, "front". With faceSplit > 1 every box
// face is cut into faceSplit x faceSplit quads (the same surfaces in more triangles), named room-NN-splitK.
SuiteRoom writeSuiteRoom(std::uint32_t seed, const std::filesystem::path& dir, int faceSplit = 1);
// Writes sealed room `seed` (kSuiteFirstSealedSeed ..): cameras "inside" and "outside".
SuiteRoom writeSealedRoom(std::uint32_t seed, const std::filesystem::path& dir);

std::uint64_t fileHash(const std::filesystem::path& gltf);  // the .gltf and its .bin

// Where the cached references live (committed; scripts/suite-references.sh writes them).
std::filesystem::path suiteReferenceDir();

}  // namespace svogi::test
