// fresnel_probe IMAGE.png EYE_X,EYE_Y,EYE_Z TARGET_X,TARGET_Y,TARGET_Z IOR X,Z...
// Checks chapter 06's Fresnel view (fresnel.view=weight: F as grey) on flat water at y = 0
// (waves.height=0): for each point (X, 0, Z) of the surface it finds the pixel where the camera
// (the chapter's Camera, at EYE looking at TARGET) sees it, reads F back from the grey and
// compares it with schlickFresnelDirectional (the chapter's default model) for the angle
// between the surface's normal on the camera's side and the view: from above, air into water
// (1, IOR); from below (EYE_Y < 0), water into air (IOR, 1), 1 past the critical angle.
// Exit 0 when every F is within 3/255 (an 8-bit grey is 1/255), 1 when not.
#include "chapters/06_fresnel_fog/optics.hpp"
#include "common/core/camera.hpp"
#include "common/core/image.hpp"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    if (argc < 6) {
        std::fprintf(stderr, "usage: fresnel_probe IMAGE.png EYE TARGET IOR X,Z...\n");
        return 2;
    }
    glm::vec3 eye(0.0f);
    glm::vec3 target(0.0f);
    if (std::sscanf(argv[2], "%f,%f,%f", &eye.x, &eye.y, &eye.z) != 3 ||
        std::sscanf(argv[3], "%f,%f,%f", &target.x, &target.y, &target.z) != 3) {
        std::fprintf(stderr, "fresnel_probe: bad EYE or TARGET (X,Y,Z)\n");
        return 2;
    }
    const float ior = std::strtof(argv[4], nullptr);
    const bool below = eye.y < 0.0f;
    const float n1 = below ? ior : 1.0f;
    const float n2 = below ? 1.0f : ior;
    try {
        const water::Image image = water::readPng(argv[1], 4);
        const auto width = static_cast<float>(image.width);
        const auto height = static_cast<float>(image.height);
        water::Camera camera;
        camera.setView({"probe", eye, target});
        const glm::mat4 viewProj = camera.projectionMatrix(width / height) * camera.viewMatrix();
        bool ok = true;
        for (int a = 5; a < argc; ++a) {
            glm::vec3 point(0.0f);
            if (std::sscanf(argv[a], "%f,%f", &point.x, &point.z) != 2) {
                std::fprintf(stderr, "fresnel_probe: bad point '%s' (X,Z)\n", argv[a]);
                return 2;
            }
            const glm::vec4 clip = viewProj * glm::vec4(point, 1.0f);
            const glm::vec2 ndc = glm::vec2(clip) / clip.w;
            const int px = static_cast<int>((ndc.x * 0.5f + 0.5f) * width);
            const int py = static_cast<int>((0.5f - ndc.y * 0.5f) * height);
            if (clip.w <= 0.0f || px < 0 || py < 0 || px >= image.width || py >= image.height) {
                std::printf("(%g, %g) is not in the picture\n", static_cast<double>(point.x),
                            static_cast<double>(point.z));
                ok = false;
                continue;
            }
            const glm::vec3 toViewer = glm::normalize(eye - point);
            const float cosTheta = std::abs(toViewer.y);  // the normal on the camera's side
            const float expected = water::schlickFresnelDirectional(cosTheta, n1, n2);
            const std::size_t i =
                (static_cast<std::size_t>(py) * static_cast<std::size_t>(image.width) +
                 static_cast<std::size_t>(px)) *
                4;
            const float shown = static_cast<float>(image.pixels[i]) / 255.0f;
            const bool near = std::abs(shown - expected) <= 3.0f / 255.0f;
            std::printf("(%g, %g): %.1f degrees, pixel (%d, %d), F shown %.4f, expected %.4f%s\n",
                        static_cast<double>(point.x), static_cast<double>(point.z),
                        static_cast<double>(glm::degrees(std::acos(cosTheta))), px, py,
                        static_cast<double>(shown), static_cast<double>(expected),
                        near ? "" : "  <- too far");
            ok = ok && near;
        }
        return ok ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "fresnel_probe: %s\n", error.what());
        return 1;
    }
}
