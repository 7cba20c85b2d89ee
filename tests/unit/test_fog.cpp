// Fog factors and Beer-Lambert absorption at chosen distances, worked out by hand.
#include "chapters/06_fresnel_fog/fog.hpp"

#include <catch2/catch.hpp>

using namespace water;

TEST_CASE("linear fog is clear before start, opaque after end, linear between", "[fog]") {
    CHECK(linearFog(0.0f, 10.0f, 30.0f) == 1.0f);
    CHECK(linearFog(10.0f, 10.0f, 30.0f) == 1.0f);
    CHECK(linearFog(15.0f, 10.0f, 30.0f) == Approx(0.75f));  // (30 - 15) / 20
    CHECK(linearFog(20.0f, 10.0f, 30.0f) == Approx(0.5f));
    CHECK(linearFog(30.0f, 10.0f, 30.0f) == 0.0f);
    CHECK(linearFog(100.0f, 10.0f, 30.0f) == 0.0f);
    // A degenerate range is a step, not a division by zero.
    CHECK(linearFog(4.9f, 5.0f, 5.0f) == 1.0f);
    CHECK(linearFog(5.0f, 5.0f, 5.0f) == 0.0f);
    CHECK(linearFog(6.0f, 5.0f, 2.0f) == 0.0f);
}

TEST_CASE("exp and exp2 fog at chosen distances", "[fog]") {
    CHECK(expFog(0.0f, 0.1f) == 1.0f);
    CHECK(expFog(10.0f, 0.1f) == Approx(0.3678794f));  // exp(-1)
    CHECK(expFog(5.0f, 0.1f) == Approx(0.6065307f));   // exp(-0.5)
    CHECK(exp2Fog(0.0f, 0.1f) == 1.0f);
    CHECK(exp2Fog(10.0f, 0.1f) == Approx(0.3678794f));  // exp(-(1)^2)
    CHECK(exp2Fog(5.0f, 0.1f) == Approx(0.7788008f));   // exp(-(0.5)^2) = exp(-0.25)
    CHECK(exp2Fog(20.0f, 0.1f) == Approx(0.0183156f));  // exp(-4)
    // exp2 stays clearer than exp near the camera and falls off faster beyond 1 / density.
    CHECK(exp2Fog(5.0f, 0.1f) > expFog(5.0f, 0.1f));
    CHECK(exp2Fog(20.0f, 0.1f) < expFog(20.0f, 0.1f));  // exp(-4) < exp(-2)
}

TEST_CASE("the sky fades into fog below its direction height", "[fog]") {
    CHECK(skyFog(-0.5f, 0.2f) == 0.0f);  // below the horizon: all fog
    CHECK(skyFog(0.0f, 0.2f) == 0.0f);
    CHECK(skyFog(0.1f, 0.2f) == Approx(0.5f));       // smoothstep at the middle
    CHECK(skyFog(0.05f, 0.2f) == Approx(0.15625f));  // t = 0.25: 3 t^2 - 2 t^3
    CHECK(skyFog(0.2f, 0.2f) == 1.0f);
    CHECK(skyFog(0.9f, 0.2f) == 1.0f);
    // It rises monotonically, and a zero height is a step at the horizon, not a NaN.
    float previous = 0.0f;
    for (int i = 0; i <= 100; ++i) {
        const float f = skyFog(0.003f * static_cast<float>(i), 0.2f);
        CHECK(f >= previous);
        previous = f;
    }
    CHECK(skyFog(0.01f, 0.0f) == 1.0f);
    CHECK(skyFog(-0.01f, 0.0f) == 0.0f);
}

TEST_CASE("Beer-Lambert in clear water: red goes first", "[fog]") {
    const glm::vec3 sigma = clearWaterAbsorption();
    CHECK(sigma.r == Approx(0.340f));
    CHECK(sigma.g == Approx(0.0565f));
    CHECK(sigma.b == Approx(0.00922f));
    const glm::vec3 none = beerLambertTransmittance(sigma, 0.0f);
    CHECK(none.r == 1.0f);
    CHECK(none.g == 1.0f);
    CHECK(none.b == 1.0f);
    // 1 m: exp(-0.340) = 0.7117703, exp(-0.0565) = 0.9450665, exp(-0.00922) = 0.9908224
    const glm::vec3 oneMetre = beerLambertTransmittance(sigma, 1.0f);
    CHECK(oneMetre.r == Approx(0.7117703f));
    CHECK(oneMetre.g == Approx(0.9450665f));
    CHECK(oneMetre.b == Approx(0.9908224f));
    // 10 m: exp(-3.40) = 0.0333733, exp(-0.565) = 0.5683601, exp(-0.0922) = 0.9119227
    const glm::vec3 tenMetres = beerLambertTransmittance(sigma, 10.0f);
    CHECK(tenMetres.r == Approx(0.0333733f));
    CHECK(tenMetres.g == Approx(0.5683601f));
    CHECK(tenMetres.b == Approx(0.9119227f));
    CHECK(tenMetres.r < tenMetres.g);
    CHECK(tenMetres.g < tenMetres.b);
    // Two paths in a row multiply: T(3) T(7) = T(10).
    const glm::vec3 split =
        beerLambertTransmittance(sigma, 3.0f) * beerLambertTransmittance(sigma, 7.0f);
    CHECK(split.r == Approx(tenMetres.r));
    CHECK(split.b == Approx(tenMetres.b));
}
