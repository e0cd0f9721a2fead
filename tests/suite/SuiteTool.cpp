// svogi_suite: writes the generated rooms (tests/support/RoomSuite.h) and their cached CPU references.
//
//   svogi_suite write DIR                 the rooms and sealed rooms as glTF, one line each on stdout
//   svogi_suite compare ROOM IMAGE.hdr    relative MAE and energy of an indirect-diffuse image against ROOM's
//                                         reference (room-07, or a .hdr file)
//   svogi_suite reference FILE CAMERA SAMPLES OUT.hdr   one indirect-diffuse reference of any scene, 128x128
//   svogi_suite breakdown ROOM IMAGE.hdr NORMAL.png   the relative MAE split by where the receivers face
//                                         (the `normal` view): per facing, its share of the pixels, its part
//                                         of the MAE and its energy
//   svogi_suite leak INSIDE.hdr OUTSIDE.hdr   a sealed room's leak: the mean of its inside's indirect-diffuse
//                                         view over that of its outside's direct-diffuse view, in percent
//   svogi_suite show OUT.png EXPOSURE IMAGE.hdr...   linear images x EXPOSURE, gamma 2.2, side by side at 2x
//   svogi_suite noise SEED SAMPLES        how far two references of one room differ at SAMPLES per pixel
//   svogi_suite ideal SEED CONES APERTURE OUT.hdr [RAYS]   the ideal cone tracer's image of room SEED with
//                                         another cone set (CONES cones of APERTURE degrees, as
//                                         GiPass::coneSet lays them) and RAYS rays per cone (the cache's
//                                         1,024 unless told): the error of that set without the voxels, plus
//                                         its own noise
//   svogi_suite ideal-rings SEED PREFIX [RAYS]   the ideal cone tracer's image of room SEED with the
//                                         default cones, ring by ring (PREFIX-ring0.hdr the centre cone,
//                                         -ring1 the inner ring, -ring2 the outer; -all their sum,
//                                         `ideal`'s image with the default cones): with `svogi render
//                                         --cone-ring`, the voxel estimate's error ring by ring
//                                         (scripts/ring-errors.py)
//   svogi_suite references [FIRST LAST]   indirect-diffuse references and the ideal cone tracer's images
//                                         of rooms FIRST..LAST into tests/suite/references, and the manifest
//
// A reference is the mean of batches of 1024 Monte-Carlo samples per pixel with seeds 1, 2, 3, ... The odd
// and the even batches make two independent references; batches are added in pairs until those two differ by
// at most kSeedDifference (relative MAE, as the tests measure), and the stored image is their mean.
// scripts/suite-references.sh runs this; nothing in the cache is made by hand.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <type_traits>

#include "cpu/Image.h"
#include "cpu/RayTracer.h"
#include "gi/GiPass.h"
#include "scene/Scene.h"
#include "support/RoomSuite.h"

using namespace svogi;

namespace {

constexpr int kPixels = 128;
constexpr int kBatchSamples = 1024;
constexpr int kMaxBatches = 32;
constexpr double kSeedDifference = 0.03;
constexpr int kIdealRaysPerCone = test::kSuiteIdealRaysPerCone;
// Names the CPU estimator (engine/cpu/RayTracer.cpp): a cached reference of another estimator is redone.
constexpr const char* kEstimator = "mis cosine + sub-triangle area, stratified, v1";

cpu::ImageF scaled(const cpu::ImageF& a, float s) {
    cpu::ImageF r = a;
    for (float& v : r.rgba) v *= s;
    return r;
}
void accumulate(cpu::ImageF& sum, const cpu::ImageF& a) {
    if (sum.rgba.empty()) {
        sum = a;
        return;
    }
    for (size_t i = 0; i < sum.rgba.size(); ++i) sum.rgba[i] += a.rgba[i];
}
cpu::ImageF mean2(const cpu::ImageF& a, const cpu::ImageF& b) {
    cpu::ImageF r = a;
    for (size_t i = 0; i < r.rgba.size(); ++i) r.rgba[i] = 0.5f * (a.rgba[i] + b.rgba[i]);
    return r;
}

// Which way a pixel's receiver faces, from the `normal` view's PNG (n * 0.5 + 0.5 in 8 bits; the .hdr cannot
// hold negative values; no surface: not unit length).
constexpr const char* kFacings[] = {"up", "down", "+x", "-x", "+z", "other", "none"};
int facingOf(const std::uint8_t* n8) {
    const glm::vec3 n = glm::vec3(n8[0], n8[1], n8[2]) / 127.5f - 1.0f;
    if (std::abs(glm::length(n) - 1.0f) > 0.1f) return 6;
    if (n.y > 0.7f) return 0;
    if (n.y < -0.7f) return 1;
    if (n.x > 0.7f) return 2;
    if (n.x < -0.7f) return 3;
    if (n.z > 0.7f) return 4;
    return 5;
}
// Per facing: its share of the pixels, its part of the relative MAE (the parts add up to the whole) and its
// energy (the image's sum over the reference's there). One line, for scripts.
void printBreakdown(const cpu::ImageF& ref, const cpu::ImageF& img, const cpu::Image8& normals) {
    double err[7] = {}, sumImg[7] = {}, sumRef[7] = {}, total = 0.0;
    int pixels[7] = {};
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            const int k = facingOf(normals.at(x, y));
            ++pixels[k];
            for (int c = 0; c < 3; ++c) {
                err[k] += std::abs(img.at(x, y)[c] - ref.at(x, y)[c]);
                sumImg[k] += img.at(x, y)[c];
                sumRef[k] += ref.at(x, y)[c];
                total += ref.at(x, y)[c];
            }
        }
    std::printf("breakdown");
    for (int k = 0; k < 7; ++k)
        std::printf(" %s %.3f %.4f %.2f", kFacings[k],
                    static_cast<double>(pixels[k]) / (ref.width * ref.height),
                    total > 0.0 ? err[k] / total : 0.0, sumRef[k] > 0.0 ? sumImg[k] / sumRef[k] : 0.0);
    std::printf("\n");
}

nlohmann::json readManifest(const std::filesystem::path& file) {
    if (!std::filesystem::exists(file)) return nlohmann::json::object();
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

// The ideal cone tracer's image with a cone set laid out as the GPU's: the error of those cones themselves
// (idealFor: the default set's, into the cache).
cpu::ImageF idealImage(const cpu::RayTracer& rt, const cpu::ReferenceCamera& cam, int coneCount,
                       float apertureDeg, int raysPerCone = kIdealRaysPerCone) {
    std::vector<glm::vec4> cones(static_cast<size_t>(coneCount));
    gi::GiPass::coneSet(coneCount, glm::radians(apertureDeg), cones.data());
    return cpu::renderIdealConeIndirect(rt, cam, kPixels, kPixels, cones, glm::radians(apertureDeg),
                                        raysPerCone);
}
nlohmann::json idealFor(const test::SuiteRoom& room, const cpu::RayTracer& rt,
                        const cpu::ReferenceCamera& cam) {
    const gi::GiSettings defaults;
    cpu::writeHdr(test::suiteReferenceDir() / (room.name + "-ideal.hdr"),
                  idealImage(rt, cam, defaults.coneCount, defaults.apertureDeg));
    return {{"cones", defaults.coneCount},
            {"aperture_deg", defaults.apertureDeg},
            {"rays_per_cone", kIdealRaysPerCone}};
}

// Whether a room's cached ideal image was traced with today's default cones.
bool idealIsCurrent(const test::SuiteRoom& room, const nlohmann::json& entry) {
    const gi::GiSettings defaults;
    return std::filesystem::exists(test::suiteReferenceDir() / (room.name + "-ideal.hdr")) &&
           entry.contains("ideal") && entry["ideal"].value("cones", 0) == defaults.coneCount &&
           entry["ideal"].value("aperture_deg", 0.0f) == defaults.apertureDeg &&
           entry["ideal"].value("rays_per_cone", 0) == kIdealRaysPerCone;
}

// The room's reference and ideal cone image into the cache and its manifest entry, or (idealOnly, where the
// reference is current but the default cones changed) only the ideal image.
void referenceFor(const test::SuiteRoom& room, const std::string& camera, nlohmann::json& manifest,
                  bool idealOnly) {
    const auto start = std::chrono::steady_clock::now();
    const scene::Scene s = scene::loadScene(room.gltf);
    const cpu::RayTracer rt(s);
    const scene::Camera* view = s.findCamera(camera);
    if (!view) throw std::runtime_error(room.gltf.string() + ": no camera '" + camera + "'");
    const auto cam = cpu::ReferenceCamera::from(*view, kPixels, kPixels);
    if (idealOnly) {
        manifest[room.name]["ideal"] = idealFor(room, rt, cam);
        std::printf("%s: ideal cone image redone for the default cones and rays\n", room.name.c_str());
        std::fflush(stdout);
        return;
    }
    cpu::ImageF odd, even;
    int batches = 0;
    double difference = 1.0;
    while (batches < kMaxBatches) {
        for (int k = 0; k < 2; ++k) {
            ++batches;
            accumulate(k == 0 ? odd : even,
                       cpu::renderIndirectDiffuse(rt, cam, kPixels, kPixels,
                                                  {kBatchSamples, static_cast<std::uint32_t>(batches)}));
        }
        const float share = 2.0f / static_cast<float>(batches);
        difference = cpu::relativeMeanAbsoluteError(scaled(odd, share), scaled(even, share));
        if (difference <= kSeedDifference) break;
    }
    const float share = 2.0f / static_cast<float>(batches);
    const auto dir = test::suiteReferenceDir();
    std::filesystem::create_directories(dir);
    cpu::writeHdr(dir / (room.name + "-indirect.hdr"), mean2(scaled(odd, share), scaled(even, share)));

    const nlohmann::json ideal = idealFor(room, rt, cam);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    manifest[room.name] = {{"hash", std::to_string(room.hash)},
                           {"estimator", kEstimator},
                           {"camera", camera},
                           {"description", room.description},
                           {"samples_per_pixel", batches * kBatchSamples},
                           {"seed_difference", difference},
                           {"ideal", ideal},
                           {"seconds", seconds}};
    std::printf("%s: %d samples per pixel, two references differ by %.4f (%.0f s)\n", room.name.c_str(),
                batches * kBatchSamples, difference, seconds);
    std::fflush(stdout);
}

// A whole-number (int) or finite decimal (float) argument, or a one-line error naming it ("12x" and "" are
// not numbers).
template <typename T>
T numberArg(const char* arg, const char* what) {
    std::size_t used = 0;
    T v{};
    try {
        if constexpr (std::is_same_v<T, int>)
            v = std::stoi(arg, &used);
        else
            v = std::stof(arg, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || arg[used] != '\0' || !std::isfinite(static_cast<float>(v)))
        throw std::runtime_error(std::string(what) + " '" + arg + "' is not a " +
                                 (std::is_same_v<T, int> ? "whole number" : "number"));
    return v;
}
int intArg(const char* arg, const char* what) {
    return numberArg<int>(arg, what);
}
float floatArg(const char* arg, const char* what) {
    return numberArg<float>(arg, what);
}

// Room SEED written to a scratch folder, for the commands that trace one room by itself.
test::SuiteRoom scratchRoom(const char* seed) {
    return test::writeSuiteRoom(static_cast<std::uint32_t>(intArg(seed, "SEED")),
                                std::filesystem::temp_directory_path() / "svogi-suite-rooms");
}
// The suite's view of a room: its front camera at the references' size.
cpu::ReferenceCamera frontCamera(const scene::Scene& s, const std::filesystem::path& file) {
    const scene::Camera* front = s.findCamera("front");
    if (!front) throw std::runtime_error(file.string() + ": no camera 'front'");
    return cpu::ReferenceCamera::from(*front, kPixels, kPixels);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const std::string cmd = argc > 1 ? argv[1] : "";
        if (cmd == "write" && argc == 3) {
            for (std::uint32_t seed = 1; seed <= test::kSuiteRooms; ++seed) {
                const auto r = test::writeSuiteRoom(seed, argv[2]);
                std::printf("%s %s: %s\n", r.name.c_str(), test::isHeldOut(seed) ? "held-out" : "tuning",
                            r.description.c_str());
            }
            for (int k = 0; k < test::kSuiteSealedRooms; ++k) {
                const auto r = test::writeSealedRoom(test::kSuiteFirstSealedSeed + k, argv[2]);
                std::printf("%s: %s\n", r.name.c_str(), r.description.c_str());
            }
            return 0;
        }
        if (cmd == "references" && (argc == 2 || argc == 4)) {
            const int first = argc == 4 ? intArg(argv[2], "FIRST") : 1,
                      last = argc == 4 ? intArg(argv[3], "LAST") : test::kSuiteRooms;
            const auto tmp = std::filesystem::temp_directory_path() / "svogi-suite-rooms";
            const auto manifestFile = test::suiteReferenceDir() / "manifest.json";
            for (int seed = first; seed <= last; ++seed) {
                const auto room = test::writeSuiteRoom(static_cast<std::uint32_t>(seed), tmp);
                nlohmann::json manifest = readManifest(manifestFile);  // re-read: runs may go side by side
                const bool referenceCurrent = manifest.contains(room.name) &&
                                              manifest[room.name]["hash"] == std::to_string(room.hash) &&
                                              manifest[room.name].value("estimator", "") == kEstimator;
                if (referenceCurrent && idealIsCurrent(room, manifest[room.name])) {
                    std::printf("%s: cached reference is current\n", room.name.c_str());
                    continue;
                }
                referenceFor(room, "front", manifest, referenceCurrent);
                std::vector<unsigned char> bytes;
                const std::string text = manifest.dump(1) + "\n";
                bytes.assign(text.begin(), text.end());
                cpu::writeFileAtomically(manifestFile, bytes);
            }
            return 0;
        }
        if (cmd == "compare" &&
            (argc == 4 || argc == 5)) {  // an indirect-diffuse image of room ROOM against its reference
            const std::string what = argv[2];
            const auto ref =
                cpu::readHdr(what.ends_with(".hdr") ? std::filesystem::path(what)
                                                    : test::suiteReferenceDir() / (what + "-indirect.hdr"));
            const auto img = cpu::readHdr(argv[3]);
            std::printf("%s: relative MAE %.3f, energy %.2f\n", argv[2],
                        cpu::relativeMeanAbsoluteError(img, ref), cpu::meanValue(img) / cpu::meanValue(ref));
            if (argc == 5) {  // image | reference, exposed for the reference's mean, 2x
                const float exposure = static_cast<float>(0.18 / std::max(1e-6, cpu::meanValue(ref)));
                cpu::writePng(
                    argv[4],
                    cpu::sideBySide({cpu::toDisplay(img, exposure), cpu::toDisplay(ref, exposure)}, 2));
            }
            return 0;
        }
        if (cmd == "breakdown" && argc == 5) {  // ROOM|REF.hdr IMAGE.hdr NORMAL.png: the error by receiver
            const std::string what = argv[2];
            const auto ref =
                cpu::readHdr(what.ends_with(".hdr") ? std::filesystem::path(what)
                                                    : test::suiteReferenceDir() / (what + "-indirect.hdr"));
            const auto img = cpu::readHdr(argv[3]);
            const auto normals = cpu::readPng(argv[4]);
            if (img.rgba.size() != ref.rgba.size() || normals.width != ref.width ||
                normals.height != ref.height)
                throw std::runtime_error(std::string(argv[3]) +
                                         ": not the size of the reference and normals");
            printBreakdown(ref, img, normals);
            return 0;
        }
        if (cmd == "leak" && argc == 4) {  // INSIDE.hdr OUTSIDE.hdr: the inside's mean over the outside's
            const double inside = cpu::meanValue(cpu::readHdr(argv[2]));
            const double outside = cpu::meanValue(cpu::readHdr(argv[3]));
            if (!(outside > 0.0)) throw std::runtime_error(std::string(argv[3]) + ": no light outside");
            std::printf("leak %.2f %%\n", 100.0 * inside / outside);
            return 0;
        }
        if (cmd == "show" && argc >= 5) {  // OUT.png EXPOSURE IMAGE.hdr...: side by side, gamma 2.2, 2x
            std::vector<cpu::Image8> images;
            for (int i = 4; i < argc; ++i)
                images.push_back(cpu::toDisplay(cpu::readHdr(argv[i]), floatArg(argv[3], "EXPOSURE")));
            cpu::writePng(argv[2], cpu::sideBySide(images, 2));
            return 0;
        }
        if (cmd == "reference" && argc == 6) {  // any scene: FILE CAMERA SAMPLES OUT.hdr
            const scene::Scene s = scene::loadScene(argv[2]);
            const cpu::RayTracer rt(s);
            const auto* camera = s.findCamera(argv[3]);
            if (!camera) throw std::runtime_error(std::string(argv[2]) + ": no camera " + argv[3]);
            const auto cam = cpu::ReferenceCamera::from(*camera, kPixels, kPixels);
            cpu::writeHdr(argv[5], cpu::renderIndirectDiffuse(rt, cam, kPixels, kPixels,
                                                              {intArg(argv[4], "SAMPLES"), 1}));
            return 0;
        }
        if (cmd == "noise" && argc == 4) {  // how far two references of one room differ at SAMPLES
            const auto room = scratchRoom(argv[2]);
            const scene::Scene s = scene::loadScene(room.gltf);
            const cpu::RayTracer rt(s);
            const auto cam = frontCamera(s, room.gltf);
            const int samples = intArg(argv[3], "SAMPLES");
            const auto start = std::chrono::steady_clock::now();
            const auto a = cpu::renderIndirectDiffuse(rt, cam, kPixels, kPixels, {samples, 1});
            const auto b = cpu::renderIndirectDiffuse(rt, cam, kPixels, kPixels, {samples, 2});
            cpu::writePng(std::filesystem::temp_directory_path() / (room.name + "-noise.png"),
                          cpu::sideBySide({cpu::toDisplay(a, 10.0f), cpu::toDisplay(b, 10.0f)}, 2));
            std::printf(
                "%s: two references of %d samples differ by %.4f (%.1f s each)\n", room.name.c_str(), samples,
                cpu::relativeMeanAbsoluteError(a, b),
                0.5 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            return 0;
        }
        if (cmd == "ideal" && (argc == 6 || argc == 7)) {  // SEED CONES APERTURE OUT.hdr [RAYS]
            const int cones = intArg(argv[3], "CONES");
            const float aperture = floatArg(argv[4], "APERTURE");
            const int rays = argc == 7 ? intArg(argv[6], "RAYS") : kIdealRaysPerCone;
            if (rays < 1) throw std::runtime_error("ideal: RAYS must be at least 1");
            if (cones < 1 || cones > static_cast<int>(gpu::kMaxCones) ||
                !(aperture > 0.0f && aperture < 180.0f))
                throw std::runtime_error("ideal: CONES must be 1.." + std::to_string(gpu::kMaxCones) +
                                         " and APERTURE between 0 and 180 degrees");
            const auto room = scratchRoom(argv[2]);
            const scene::Scene s = scene::loadScene(room.gltf);
            const cpu::RayTracer rt(s);
            cpu::writeHdr(argv[5], idealImage(rt, frontCamera(s, room.gltf), cones, aperture, rays));
            return 0;
        }
        if (cmd == "ideal-rings" && (argc == 4 || argc == 5)) {  // SEED OUT_PREFIX [RAYS]
            const int rays = argc == 5 ? intArg(argv[4], "RAYS") : kIdealRaysPerCone;
            if (rays < 1) throw std::runtime_error("ideal-rings: RAYS must be at least 1");
            const auto room = scratchRoom(argv[2]);
            const scene::Scene s = scene::loadScene(room.gltf);
            const cpu::RayTracer rt(s);
            const auto cam = frontCamera(s, room.gltf);
            const gi::GiSettings defaults;
            std::vector<glm::vec4> cones(static_cast<size_t>(defaults.coneCount));
            gi::GiPass::coneSet(defaults.coneCount, glm::radians(defaults.apertureDeg), cones.data());
            std::vector<int> ringOf(cones.size());
            for (size_t i = 0; i < cones.size(); ++i)
                ringOf[i] = gi::GiPass::coneRingOf(defaults.coneCount, static_cast<int>(i));
            const std::vector<cpu::ImageF> images = cpu::renderIdealConeIndirectParts(
                rt, cam, kPixels, kPixels, cones, ringOf, glm::radians(defaults.apertureDeg), rays);
            const int rings = static_cast<int>(images.size());
            cpu::ImageF all = images[0];
            for (int r = 0; r < rings; ++r) {
                cpu::writeHdr(std::string(argv[3]) + "-ring" + std::to_string(r) + ".hdr",
                              images[static_cast<size_t>(r)]);
                if (r > 0)
                    for (size_t i = 0; i < all.rgba.size(); ++i)
                        if (i % 4 != 3) all.rgba[i] += images[static_cast<size_t>(r)].rgba[i];
            }
            cpu::writeHdr(std::string(argv[3]) + "-all.hdr", all);  // the rings together: `ideal`'s image
            return 0;
        }
        std::fprintf(stderr,
                     "usage: svogi_suite write DIR | references [FIRST LAST] | noise ROOM SAMPLES | compare "
                     "ROOM|REF.hdr IMAGE.hdr [OUT.png] | breakdown ROOM IMAGE.hdr NORMAL.png | leak "
                     "INSIDE.hdr OUTSIDE.hdr | reference FILE CAMERA "
                     "SAMPLES OUT.hdr | show OUT.png EXPOSURE IMAGE.hdr... | ideal SEED CONES APERTURE "
                     "OUT.hdr [RAYS] | ideal-rings SEED PREFIX [RAYS]\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "svogi_suite: %s\n", e.what());
        return 1;
    }
}
