// ADS terms against values worked out by hand (the arithmetic is in the comments).
#include "chapters/01_ads_lighting/lighting.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

using namespace water;

TEST_CASE("ambient term is I_global times k_a per channel", "[lighting]") {
    // 0.5 * (0.24725, 0.1995, 0.0745) = (0.123625, 0.09975, 0.03725)
    const glm::vec3 a = ambientTerm(glm::vec3(0.5f), materialPreset("gold").ambient);
    CHECK(a.r == Approx(0.123625f));
    CHECK(a.g == Approx(0.09975f));
    CHECK(a.b == Approx(0.03725f));
}

TEST_CASE("diffuse term follows the cosine of the light angle", "[lighting]") {
    const glm::vec3 n(0.0f, 1.0f, 0.0f);
    const glm::vec3 kd(0.75164f, 0.60648f, 0.22648f);
    // Light at 45 degrees: N.L = cos 45 = 0.7071068; 0.75164 * 0.7071068 = 0.5314887
    const glm::vec3 at45 = diffuseTerm(glm::vec3(1.0f), kd, n, glm::normalize(glm::vec3(1, 1, 0)));
    CHECK(at45.r == Approx(0.5314887f));
    // Overhead light: N.L = 1, the full k_d times the light colour (0.5, 1, 2).
    const glm::vec3 overhead = diffuseTerm({0.5f, 1.0f, 2.0f}, kd, n, n);
    CHECK(overhead.r == Approx(0.37582f));
    CHECK(overhead.g == Approx(0.60648f));
    CHECK(overhead.b == Approx(0.45296f));
    // Light below the surface: max(N.L, 0) = 0.
    CHECK(glm::length(diffuseTerm(glm::vec3(1.0f), kd, n, -n)) == 0.0f);
}

TEST_CASE("Phong specular is max(R.V,0)^alpha", "[lighting]") {
    const glm::vec3 n(0.0f, 1.0f, 0.0f);
    const glm::vec3 l(0.6f, 0.8f, 0.0f);
    // R = reflect(-L, N) = (-0.6, 0.8, 0); a viewer exactly along R sees R.V = 1.
    CHECK(phongSpecular(n, l, {-0.6f, 0.8f, 0.0f}, 50.0f) == Approx(1.0f));
    // Viewer overhead: R.V = 0.8; 0.8^2 = 0.64 and 0.8^10 = 0.1073742
    CHECK(phongSpecular(n, l, n, 2.0f) == Approx(0.64f));
    CHECK(phongSpecular(n, l, n, 10.0f) == Approx(0.1073742f));
    // Viewer off to the side: R.V = (-0.6)(0.6) + (0.8)(0) + 0(0.8) = -0.36 < 0, so 0
    CHECK(phongSpecular(n, l, {0.6f, 0.0f, 0.8f}, 2.0f) == Approx(0.0f).margin(1e-7));
    // Light behind the surface: no highlight even if R.V > 0.
    CHECK(phongSpecular(n, {0.6f, -0.8f, 0.0f}, {-0.6f, -0.8f, 0.0f}, 2.0f) == 0.0f);
}

TEST_CASE("Blinn-Phong specular is max(N.H,0)^alpha", "[lighting]") {
    const glm::vec3 n(0.0f, 1.0f, 0.0f);
    // L = (0.6, 0.8, 0), V = (0, 1, 0): L + V = (0.6, 1.8, 0), |L+V| = sqrt(3.6) = 1.8973666,
    // N.H = 1.8 / 1.8973666 = 0.9486833, squared = 0.9
    CHECK(blinnPhongSpecular(n, {0.6f, 0.8f, 0.0f}, n, 2.0f) == Approx(0.9f));
    // Mirror configuration: H = N, the factor is 1 for any exponent.
    CHECK(blinnPhongSpecular(n, {0.6f, 0.8f, 0.0f}, {-0.6f, 0.8f, 0.0f}, 80.0f) == Approx(1.0f));
    CHECK(blinnPhongSpecular(n, -n, n, 2.0f) == 0.0f);
}

TEST_CASE("Blinn-Phong is broader than Phong at the same exponent", "[lighting]") {
    // Away from the mirror direction N.H > R.V, so the highlight spreads wider.
    const glm::vec3 n(0.0f, 1.0f, 0.0f);
    const glm::vec3 l(0.6f, 0.8f, 0.0f);
    CHECK(blinnPhongSpecular(n, l, n, 16.0f) > phongSpecular(n, l, n, 16.0f));
}

TEST_CASE("specular term scales k_s by the light and the factor", "[lighting]") {
    // (1, 0.5, 0) * 0.5 * 0.64 = (0.32, 0.16, 0)
    const glm::vec3 s = specularTerm({1.0f, 0.5f, 0.0f}, glm::vec3(0.5f), 0.64f);
    CHECK(s.r == Approx(0.32f));
    CHECK(s.g == Approx(0.16f));
    CHECK(s.b == 0.0f);
}

TEST_CASE("material presets carry the published table values", "[lighting]") {
    // Gold: shininess 0.4 * 128 = 51.2; jade 0.1 * 128 = 12.8; pearl 0.088 * 128 = 11.264
    CHECK(materialPreset("gold").shininess == Approx(51.2f));
    CHECK(materialPreset("jade").diffuse.g == Approx(0.89f));
    CHECK(materialPreset("pearl").shininess == Approx(11.264f));
    CHECK(materialPreset("silver").specular.r == Approx(0.508273f));
    CHECK(materialPresets().size() >= 8);
    CHECK_THROWS_AS(materialPreset("unobtainium"), std::out_of_range);
    for (const Material& m : materialPresets()) {
        INFO(m.name);
        CHECK(m.shininess > 0.0f);
        for (int c = 0; c < 3; ++c) {
            CHECK(m.ambient[c] >= 0.0f);
            CHECK(m.diffuse[c] <= 1.0f);
        }
    }
}

TEST_CASE("the normal matrix keeps normals perpendicular under non-uniform scaling", "[lighting]") {
    // Scale x by 2: the surface x + y = 0 becomes x/2 + y = 0, i.e. x + 2y = 0, whose normal is
    // (1, 2, 0)/sqrt(5). The inverse transpose of diag(2, 1, 1) is diag(0.5, 1, 1), which
    // takes the old normal (1, 1, 0) to (0.5, 1, 0): the same direction, (1, 2, 0)/2.
    const glm::mat4 model = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 1.0f, 1.0f));
    const glm::vec3 n = normalMatrix(model) * glm::vec3(1.0f, 1.0f, 0.0f);
    CHECK(n.x == Approx(0.5f));
    CHECK(n.y == Approx(1.0f));
    CHECK(n.z == Approx(0.0f).margin(1e-7));
    // (The model matrix itself would give (2, 1, 0), which is not perpendicular to the
    // surface's scaled tangent (2, -1, 0): the dot product is 3.)
    const glm::vec3 tangent = glm::mat3(model) * glm::vec3(1.0f, -1.0f, 0.0f);  // (2, -1, 0)
    CHECK(glm::dot(n, tangent) == Approx(0.0f).margin(1e-6));                   // 1 - 1
    // Under any model matrix (here a turn, a non-uniform scale and a move), each tangent t of
    // the surface goes to M t and the normal to normalMatrix(M) n, which must stay perpendicular
    // to all of them: dot(N n, M t) = n^T N^T M t = n^T t = 0 exactly when N^T M = I. A diagonal
    // scale alone cannot tell the inverse transpose from the inverse; this one can.
    const glm::mat4 general =
        glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, 2.0f, 3.0f)) *
        glm::rotate(glm::mat4(1.0f), 0.4f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f))) *
        glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 0.5f, 3.0f));
    const glm::vec3 surfaceNormal = glm::normalize(glm::vec3(1.0f, 1.0f, 1.0f));
    const glm::vec3 worldNormal = normalMatrix(general) * surfaceNormal;
    for (const glm::vec3 t : {glm::vec3(1.0f, -1.0f, 0.0f), glm::vec3(0.0f, 1.0f, -1.0f),
                              glm::vec3(1.0f, 0.0f, -1.0f)}) {
        INFO("tangent " << t.x << ", " << t.y << ", " << t.z);
        CHECK(glm::dot(worldNormal, glm::mat3(general) * t) == Approx(0.0f).margin(1e-5));
    }
    // The move does not turn normals.
    const glm::mat3 moved = normalMatrix(general);
    const glm::mat3 unmoved = normalMatrix(
        glm::rotate(glm::mat4(1.0f), 0.4f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f))) *
        glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 0.5f, 3.0f)));
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            CHECK(moved[c][r] == Approx(unmoved[c][r]).margin(1e-6));
        }
    }
    // A rotation is its own inverse transpose.
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::mat3 m = normalMatrix(turn);
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            CHECK(m[c][r] == Approx(turn[c][r]).margin(1e-6));
        }
    }
}
