// waterline_probe IMAGE.png
// Checks chapter 07's floating ball against the water it floats on, in the picture: rendered
// with --view surface --time 2 --set float.model=follow --set fresnel.view=weight (the water as
// grey, the ball in its colour), the column through the ball's centre shows the ball down to
// its waterline, then the water in front of it. This tool rebuilds what the chapter computes on
// the CPU with the chapter's defaults (noise 256^3, seed 42, zoom 32; the course paper's waves at
// scale 2, weight 0.75, waves.height 0.25; the ball: radius 0.3 m, density 500, at (-2.5, 2.4)),
// finds where in that column a camera ray first meets the ball and first meets the water before the
// ball, and requires the ball's top row within 1 pixel and its change from ball to water within
// 2 there.
#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/volume_sampler.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "chapters/07_animated_water/floating.hpp"
#include "common/core/camera.hpp"
#include "common/core/image.hpp"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: waterline_probe IMAGE.png\n");
        return 2;
    }
    try {
        const water::Image image = water::readPng(argv[1], 4);
        // The height texture as the chapter makes it (chapters/04_sine_waves/wave_texture.cpp), in
        // halves.
        const water::NoiseVolume random = water::randomVolume({256, 256, 256}, 42);
        const water::NoiseVolume turbulence = water::turbulenceVolume(random, 32);
        std::vector<water::Wave> waves = water::poolWaves();  // chapter 07's waves.preset
        for (water::Wave& w : waves) {
            w.timeFrequency = water::snapTimeFrequency(w.timeFrequency);
        }
        water::NoiseVolume heights;
        water::fillWaveVolume(turbulence, waves, {8.0f, 2.0f, 0.75f}, heights);
        double sum = 0.0;
        for (float& v : heights.values) {
            sum += v;
            v = water::floatFromHalf(water::halfFromFloat(v));
        }
        const float mean = static_cast<float>(sum / static_cast<double>(heights.values.size()));
        const float slice = water::waveVolumeSliceCoordinate(2.0f, 256);
        const auto surface = [&](float x, float z) {
            return 0.25f *
                   (water::sampleVolumeLinear(heights, {x / 8.0f + 0.5f, z / 8.0f + 0.5f, slice}) -
                    mean);
        };
        // The ball resting on that surface (chapters/07_animated_water/floating_objects.cpp).
        const water::Hull hull{water::discHullSamples(0.3f, 6), 0.6f, 500.0f};
        const water::FloatPose pose = water::followSurface(hull, {-2.5f, 2.4f}, 0.0f, surface);
        const glm::vec3 centre = pose.position;
        const float radius = 0.3f;

        water::Camera camera;
        camera.setView({"surface", {-3.5f, 0.22f, 3.7f}, {-1.2f, 0.0f, 0.6f}});
        const auto width = static_cast<float>(image.width);
        const auto height = static_cast<float>(image.height);
        const glm::mat4 viewProj = camera.projectionMatrix(width / height) * camera.viewMatrix();
        const glm::mat4 inverse = glm::inverse(viewProj);
        const glm::vec4 clip = viewProj * glm::vec4(centre, 1.0f);
        const int column = static_cast<int>((clip.x / clip.w * 0.5f + 0.5f) * width);

        // Down the column: the first row whose ray meets the ball (its top, above the water),
        // and the first whose ray meets the water before the ball.
        std::optional<int> expectedTop;
        std::optional<int> expected;
        for (int row = 0; row < image.height && !expected; ++row) {
            const glm::vec2 ndc((static_cast<float>(column) + 0.5f) / width * 2.0f - 1.0f,
                                1.0f - (static_cast<float>(row) + 0.5f) / height * 2.0f);
            const glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f);
            const glm::vec4 b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
            const glm::vec3 from = glm::vec3(a) / a.w;
            const glm::vec3 dir = glm::normalize(glm::vec3(b) / b.w - from);
            const glm::vec3 oc = from - centre;
            const float bq = glm::dot(oc, dir);
            const float disc = bq * bq - (glm::dot(oc, oc) - radius * radius);
            if (disc < 0.0f) {
                continue;  // above or beside the ball
            }
            if (!expectedTop) {
                expectedTop = row;
            }
            const float hit = -bq - std::sqrt(disc);
            // March back from the ball towards the camera: is the water in between?
            for (float t = hit; t > hit - 1.0f; t -= 0.001f) {
                const glm::vec3 p = from + dir * t;
                if (p.y < surface(p.x, p.z)) {
                    expected = row;
                    break;
                }
            }
        }
        if (!expected) {
            std::printf("the ball's column %d never shows the water\n", column);
            return 1;
        }
        // In the picture: the ball is green (G well above R and B), the water grey (F).
        std::optional<int> shown;
        std::optional<int> shownTop;
        bool seenBall = false;
        for (int row = 0; row < image.height; ++row) {
            const std::size_t i =
                (static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
                 static_cast<std::size_t>(column)) *
                4;
            const int r = image.pixels[i], g = image.pixels[i + 1], b = image.pixels[i + 2];
            const bool green = g > r + 10 && g > b + 10;  // its dark side too
            if (green) {
                if (!seenBall) {
                    shownTop = row;
                }
                seenBall = true;
            } else if (seenBall) {
                shown = row;
                break;
            }
        }
        if (!shown) {
            std::printf("no ball, or no water under it, in column %d\n", column);
            return 1;
        }
        // The waterline within 2 pixels (the crests in front decide it); the ball's top, which
        // only the ball's height decides, within 1 (3 cm off moves it 5 rows).
        const bool near = std::abs(*shown - *expected) <= 2;
        const bool topNear = std::abs(*shownTop - *expectedTop) <= 1;
        std::printf(
            "ball at (%.3f, %.3f, %.3f); column %d: its top at row %d, the CPU says %d%s; the "
            "water begins at row %d, the CPU says %d%s\n",
            static_cast<double>(centre.x), static_cast<double>(centre.y),
            static_cast<double>(centre.z), column, *shownTop, *expectedTop,
            topNear ? "" : "  <- too far", *shown, *expected, near ? "" : "  <- too far");
        return near && topNear ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "waterline_probe: %s\n", error.what());
        return 1;
    }
}
