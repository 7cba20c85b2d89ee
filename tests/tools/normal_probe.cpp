// normal_probe IMAGE.png METHOD X,Z...
// Checks chapter 05's normal view (normals.view=normals, colour = n / 2 + 1/2) against the C++
// twins: it builds the chapter's default height volume on the CPU exactly as the chapter does
// (noise 256^3, seed 42, zoom 32; the course paper's waves at scale 2 and weight 0.75; t = 2 s),
// finds where each pool point (X, Z) lies in the image of the view "top" (the same Camera as the
// chapter), decodes the pixel's colour into a normal and compares it with
// volumeThreePointNormal, volumeForwardNormal or volumeCentralNormal (METHOD
// threePoint|forward|central) at that point, with
// the chapter's step (1 texel) and height scale (waves.height 0.25 x normals.strength 4).
// Exit 0 when every normal is within 1.5 degrees (8-bit colour is about 0.5 degree), 1 when not.
#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/half_float.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "chapters/05_wave_normals/height_normals.hpp"
#include "common/core/camera.hpp"
#include "common/core/image.hpp"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: normal_probe IMAGE.png threePoint|forward|central X,Z...\n");
        return 2;
    }
    const std::string method = argv[2];
    if (method != "threePoint" && method != "forward" && method != "central") {
        std::fprintf(stderr, "normal_probe: unknown method '%s'\n", method.c_str());
        return 2;
    }
    try {
        const water::Image image = water::readPng(argv[1], 4);
        // The chapter's defaults (chapters/05_wave_normals/lit_waves.cpp and what it builds on).
        const float poolWidth = 8.0f;
        const float time = 2.0f;
        const water::NoiseVolume random = water::randomVolume({256, 256, 256}, 42);
        const water::NoiseVolume turbulence = water::turbulenceVolume(random, 32);
        std::vector<water::Wave> waves = water::paperWaves();
        for (water::Wave& w : waves) {
            w.timeFrequency = water::snapTimeFrequency(w.timeFrequency);
        }
        water::WaveVolumeParams build;
        build.poolWidth = poolWidth;
        build.scale = 2.0f;
        build.weight = 0.75f;
        water::NoiseVolume heights;
        water::fillWaveVolume(turbulence, waves, build, heights);
        for (float& v : heights.values) {  // the texture holds half floats
            v = water::floatFromHalf(water::halfFromFloat(v));
        }
        water::HeightVolume field;
        field.volume = &heights;
        field.poolWidth = poolWidth;
        field.heightScale = 0.25f * 4.0f;
        field.mean = water::waveVolumeMean(waves, build, water::volumeMean(turbulence));
        field.slice = water::waveVolumeSliceCoordinate(time, 256);
        water::HeightVolume drawn = field;  // the heights as the grid is displaced by them
        drawn.heightScale = 0.25f;

        const auto width = static_cast<float>(image.width);
        const auto height = static_cast<float>(image.height);
        water::Camera camera;
        camera.setView({"top", {0.0f, 7.0f, 0.01f}, {0.0f, 0.0f, 0.0f}});
        const glm::mat4 viewProj = camera.projectionMatrix(width / height) * camera.viewMatrix();
        bool ok = true;
        for (int a = 3; a < argc; ++a) {
            float x = 0.0f;
            float z = 0.0f;
            if (std::sscanf(argv[a], "%f,%f", &x, &z) != 2) {
                std::fprintf(stderr, "normal_probe: bad point '%s' (X,Z)\n", argv[a]);
                return 2;
            }
            const glm::vec4 clip =
                viewProj * glm::vec4(x, water::volumeHeight(drawn, x, z), z, 1.0f);
            const glm::vec2 ndc = glm::vec2(clip) / clip.w;
            const int px = static_cast<int>((ndc.x * 0.5f + 0.5f) * width);
            const int py = static_cast<int>((0.5f - ndc.y * 0.5f) * height);  // from the top
            // The world point at that pixel's centre: back along the camera ray to the surface.
            const glm::mat4 inverse = glm::inverse(viewProj);
            const glm::vec2 centre((static_cast<float>(px) + 0.5f) / width * 2.0f - 1.0f,
                                   1.0f - (static_cast<float>(py) + 0.5f) / height * 2.0f);
            glm::vec4 nearPoint = inverse * glm::vec4(centre, -1.0f, 1.0f);
            glm::vec4 farPoint = inverse * glm::vec4(centre, 1.0f, 1.0f);
            const glm::vec3 from = glm::vec3(nearPoint) / nearPoint.w;
            const glm::vec3 dir = glm::normalize(glm::vec3(farPoint) / farPoint.w - from);
            glm::vec3 at = from + dir * ((0.0f - from.y) / dir.y);
            at = from + dir * ((water::volumeHeight(drawn, at.x, at.z) - from.y) / dir.y);

            const std::size_t i =
                (static_cast<std::size_t>(py) * static_cast<std::size_t>(image.width) +
                 static_cast<std::size_t>(px)) *
                4;
            const glm::vec3 shown =
                glm::vec3(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]) / 255.0f *
                    2.0f -
                1.0f;
            const glm::vec3 expected =
                method == "central"   ? water::volumeCentralNormal(field, at.x, at.z, 1.0f)
                : method == "forward" ? water::volumeForwardNormal(field, at.x, at.z, 1.0f)
                                      : water::volumeThreePointNormal(field, at.x, at.z, 1.0f);
            const float degrees = glm::degrees(
                std::acos(glm::clamp(glm::dot(glm::normalize(shown), expected), -1.0f, 1.0f)));
            const bool near = degrees <= 1.5f;
            std::printf(
                "(%g, %g): pixel (%d, %d), shown (%.3f, %.3f, %.3f), twin (%.3f, %.3f, "
                "%.3f): %.2f degrees%s\n",
                static_cast<double>(x), static_cast<double>(z), px, py,
                static_cast<double>(shown.x), static_cast<double>(shown.y),
                static_cast<double>(shown.z), static_cast<double>(expected.x),
                static_cast<double>(expected.y), static_cast<double>(expected.z),
                static_cast<double>(degrees), near ? "" : "  <- too far");
            ok = ok && near;
        }
        return ok ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "normal_probe: %s\n", error.what());
        return 1;
    }
}
