#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "chapters/02_reflection_refraction/water_math.hpp"

namespace {

constexpr float kEps = 1e-4f;

bool near(const glm::vec4& a, const glm::vec4& b, float eps = kEps) {
    return glm::length(a - b) < eps;
}
bool near(const glm::vec3& a, const glm::vec3& b, float eps = kEps) {
    return glm::length(a - b) < eps;
}
bool near(const glm::vec2& a, const glm::vec2& b, float eps = kEps) {
    return glm::length(a - b) < eps;
}
bool near(const glm::mat4& a, const glm::mat4& b, float eps = kEps) {
    for (int c = 0; c < 4; ++c) {
        if (!near(a[c], b[c], eps)) {
            return false;
        }
    }
    return true;
}

glm::vec3 transformPoint(const glm::mat4& m, glm::vec3 p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

// Camera looking along yaw (0 = -Z, positive turns towards +X) and pitch
// (positive looks up).
glm::vec3 forwardFromYawPitch(float yaw, float pitch) {
    return glm::vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                     -std::cos(yaw) * std::cos(pitch));
}

// The textbook reflection camera: eye mirrored, same yaw, pitch negated,
// world up. Its image is upside down relative to the mirror image, which the
// textbook fixes by sampling the texture at (u, 1 - v); flipping view-space y
// (diag(1,-1,1,1)) is the same thing before projection.
glm::mat4 textbookReflectedView(glm::vec3 eye, float yaw, float pitch, float waterHeight) {
    const glm::vec3 mirroredEye = water::mirrorPoint(eye, waterHeight);
    const glm::vec3 forward = forwardFromYawPitch(yaw, -pitch);
    const glm::mat4 view =
        glm::lookAt(mirroredEye, mirroredEye + forward, glm::vec3(0.0f, 1.0f, 0.0f));
    glm::mat4 flipY(1.0f);
    flipY[1][1] = -1.0f;
    return flipY * view;
}

}  // namespace

TEST_CASE("reflectionMatrix mirrors points across y = h", "[water]") {
    const glm::mat4 r = water::reflectionMatrix(1.0f);
    // (1,3,2), h = 1: y' = 2*1 - 3 = -1.
    REQUIRE(near(transformPoint(r, {1, 3, 2}), {1, -1, 2}));
    REQUIRE(near(water::mirrorPoint({1, 3, 2}, 1.0f), {1, -1, 2}));
    // A point on the plane stays put: y' = 2*1 - 1 = 1.
    REQUIRE(near(transformPoint(r, {5, 1, -7}), {5, 1, -7}));
    // h = -2.5, y = 0.5: y' = -5 - 0.5 = -5.5.
    REQUIRE(near(water::mirrorPoint({0, 0.5f, 0}, -2.5f), {0, -5.5f, 0}));
    REQUIRE(near(transformPoint(water::reflectionMatrix(-2.5f), {0, 0.5f, 0}), {0, -5.5f, 0}));
}

TEST_CASE("reflectionMatrix on directions and its algebra", "[water]") {
    const glm::mat4 r = water::reflectionMatrix(3.0f);
    // Directions (w = 0) get no translation: up becomes down, horizontal stays.
    REQUIRE(near(r * glm::vec4(0, 1, 0, 0), {0, -1, 0, 0}));
    REQUIRE(near(r * glm::vec4(1, 0, 0, 0), {1, 0, 0, 0}));
    REQUIRE(near(r * glm::vec4(0, 0, 1, 0), {0, 0, 1, 0}));
    REQUIRE(near(r * glm::vec4(2, -4, 3, 0), {2, 4, 3, 0}));
    // The origin (w = 1) maps to (0, 2h, 0) = (0, 6, 0).
    REQUIRE(near(r * glm::vec4(0, 0, 0, 1), {0, 6, 0, 1}));

    // Mirroring twice is the identity; a single mirror has determinant -1.
    REQUIRE(near(r * r, glm::mat4(1.0f)));
    REQUIRE(glm::determinant(r) == Approx(-1.0f));
}

TEST_CASE("general plane reflection", "[water]") {
    // n = (0,1,0), d = -h is the plane y = h.
    for (float h : {-2.0f, 0.0f, 1.0f, 4.5f}) {
        REQUIRE(near(water::reflectionMatrix(glm::vec4(0, 1, 0, -h)), water::reflectionMatrix(h)));
    }
    // Non-unit normal: (0,2,0,-2) is 2y - 2 = 0, i.e. y = 1.
    REQUIRE(near(water::reflectionMatrix(glm::vec4(0, 2, 0, -2)), water::reflectionMatrix(1.0f)));

    // Plane x = 1 (n = (1,0,0), d = -1): (3,5,7) -> (2*1 - 3, 5, 7) = (-1,5,7).
    const glm::mat4 rx = water::reflectionMatrix(glm::vec4(1, 0, 0, -1));
    REQUIRE(near(transformPoint(rx, {3, 5, 7}), {-1, 5, 7}));

    // Plane x + y = 0 (n = (1,1,0)/sqrt2, d = 0): x' = x - (x + y)(1,1,0),
    // so (1,2,3) -> (1 - 3, 2 - 3, 3) = (-2,-1,3).
    const float s = 1.0f / std::sqrt(2.0f);
    const glm::mat4 rd = water::reflectionMatrix(glm::vec4(s, s, 0, 0));
    REQUIRE(near(transformPoint(rd, {1, 2, 3}), {-2, -1, 3}));
    REQUIRE(near(rd * rd, glm::mat4(1.0f)));
    REQUIRE(glm::determinant(rd) == Approx(-1.0f));

    REQUIRE_THROWS_AS(water::reflectionMatrix(glm::vec4(0, 0, 0, 1)), std::invalid_argument);
}

TEST_CASE("reflectedView is view * mirror and flips handedness", "[water]") {
    const glm::mat4 view = glm::lookAt(glm::vec3(3, 4, 5), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    const float h = 0.5f;
    const glm::mat4 rv = water::reflectedView(view, h);
    REQUIRE(near(rv, view * water::reflectionMatrix(h)));
    // lookAt is a rigid motion (det +1), so the mirrored view has det -1: the
    // winding of every triangle on screen flips in the reflection pass.
    REQUIRE(glm::determinant(view) == Approx(1.0f));
    REQUIRE(glm::determinant(rv) == Approx(-1.0f));
}

TEST_CASE("reflected view under camera roll, and the negated-pitch fault", "[water]") {
    const float h = 0.0f;
    const float roll = glm::radians(20.0f);

    SECTION("hand-worked horizontal camera") {
        // Camera at (0,2,0) looking along -Z, up = (sin a, cos a, 0), a = 20 deg.
        // lookAt basis: f = (0,0,-1); s = f x up = (cos a, -sin a, 0);
        // u = s x f = (sin a, cos a, 0). View coords of q: (s.(q-e), u.(q-e), -f.(q-e)).
        const glm::vec3 eye(0, 2, 0);
        const glm::mat4 view = glm::lookAt(eye, eye + glm::vec3(0, 0, -1),
                                           glm::vec3(std::sin(roll), std::cos(roll), 0));
        // p = (0,3,-5) above the water; mirror(p) = (0,-3,-5); mirror(p) - e = (0,-5,-5):
        // x = 5 sin20 = 5 * 0.342020 = 1.710101, y = -5 cos20 = -5 * 0.939693 = -4.698463,
        // z = -5.
        const glm::vec3 p(0, 3, -5);
        const glm::vec3 expected(1.710101f, -4.698463f, -5.0f);
        REQUIRE(near(transformPoint(water::reflectedView(view, h), p), expected));
        REQUIRE(near(transformPoint(view, water::mirrorPoint(p, h)), expected));

        // Textbook: eye' = (0,-2,0), pitch 0 -> f = (0,0,-1), up (0,1,0) -> s = (1,0,0),
        // u = (0,1,0). p - eye' = (0,5,-5) -> (0,5,-5); flip y -> (0,-5,-5).
        // That is off by 1.71 in x and 0.30 in y from the correct mirror image.
        const glm::vec3 textbook = transformPoint(textbookReflectedView(eye, 0.0f, 0.0f, h), p);
        REQUIRE(near(textbook, {0, -5, -5}));
        REQUIRE(glm::length(textbook - expected) > 1.0f);

        // Without roll both agree: correct view coords are (0, -5, -5) as well
        // (sin 0 = 0, cos 0 = 1).
        const glm::mat4 level = glm::lookAt(eye, eye + glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
        REQUIRE(near(transformPoint(water::reflectedView(level, h), p), {0, -5, -5}));
    }

    SECTION("general camera with yaw, pitch and roll") {
        const float waterHeight = 1.0f;
        const glm::vec3 eye(2, 6, 8);
        const float yaw = glm::radians(-35.0f);
        const float pitch = glm::radians(-25.0f);
        const glm::vec3 forward = forwardFromYawPitch(yaw, pitch);
        const glm::mat4 rolled =
            glm::lookAt(eye, eye + forward, glm::vec3(std::sin(roll), std::cos(roll), 0));
        const glm::mat4 level = glm::lookAt(eye, eye + forward, glm::vec3(0, 1, 0));
        const glm::mat4 textbook = textbookReflectedView(eye, yaw, pitch, waterHeight);

        const glm::vec3 points[] = {{0, 3, 0}, {-4, 1.5f, -6}, {5, 8, -2}, {1, 1, 1}};
        float worstRolledError = 0.0f;
        for (const glm::vec3& p : points) {
            const glm::vec3 mirrored = water::mirrorPoint(p, waterHeight);
            // The reflected view sees p where the original view sees its mirror image.
            REQUIRE(near(transformPoint(water::reflectedView(rolled, waterHeight), p),
                         transformPoint(rolled, mirrored)));
            // Without roll the negated-pitch camera (with its v flip) is exact...
            REQUIRE(near(transformPoint(textbook, p),
                         transformPoint(water::reflectedView(level, waterHeight), p), 1e-3f));
            // ...with roll it is not.
            worstRolledError = std::max(
                worstRolledError,
                glm::length(transformPoint(textbook, p) - transformPoint(rolled, mirrored)));
        }
        REQUIRE(worstRolledError > 0.5f);
    }
}

TEST_CASE("the clip distance is the plane equation at the point", "[water]") {
    // (1, 2, 2, -3) at (1, 1, 1): 1 + 2 + 2 - 3 = 2; at the origin only d remains.
    CHECK(water::clipDistance({1.0f, 2.0f, 2.0f, -3.0f}, {1.0f, 1.0f, 1.0f}) == Approx(2.0f));
    CHECK(water::clipDistance({1.0f, 2.0f, 2.0f, -3.0f}, {0.0f, 0.0f, 0.0f}) == Approx(-3.0f));
    // With a unit normal it is the distance in metres: x = 1.5 is 0.5 beyond the plane x = 1.
    CHECK(water::clipDistance({1.0f, 0.0f, 0.0f, -1.0f}, {1.5f, 7.0f, -2.0f}) == Approx(0.5f));
}

TEST_CASE("clip planes keep the right side with an overlap", "[water]") {
    const float h = 2.0f;
    auto distance = [](glm::vec4 plane, float y) {
        return water::clipDistance(plane, glm::vec3(0.3f, y, -0.7f));
    };

    // Above, offset 0.5: plane (0,1,0,-1.5), distance y - 1.5.
    const glm::vec4 above = water::clipPlaneAbove(h, 0.5f);
    REQUIRE(near(above, {0, 1, 0, -1.5f}));
    REQUIRE(distance(above, 3.0f) == Approx(1.5f));   // well above: kept
    REQUIRE(distance(above, 1.8f) == Approx(0.3f));   // just below surface: kept (overlap)
    REQUIRE(distance(above, 1.0f) == Approx(-0.5f));  // deep: clipped

    // Above, no offset: plane (0,1,0,-2), distance y - 2.
    const glm::vec4 above0 = water::clipPlaneAbove(h, 0.0f);
    REQUIRE(distance(above0, 3.0f) == Approx(1.0f));
    REQUIRE(distance(above0, 1.8f) == Approx(-0.2f));  // just below: clipped

    // Below, offset 0.5: plane (0,-1,0,2.5), distance 2.5 - y.
    const glm::vec4 below = water::clipPlaneBelow(h, 0.5f);
    REQUIRE(near(below, {0, -1, 0, 2.5f}));
    REQUIRE(distance(below, 1.0f) == Approx(1.5f));   // under water: kept
    REQUIRE(distance(below, 2.2f) == Approx(0.3f));   // just above surface: kept (overlap)
    REQUIRE(distance(below, 3.0f) == Approx(-0.5f));  // above: clipped

    // Below, no offset: plane (0,-1,0,2), distance 2 - y.
    const glm::vec4 below0 = water::clipPlaneBelow(h, 0.0f);
    REQUIRE(distance(below0, 1.0f) == Approx(1.0f));
    REQUIRE(distance(below0, 2.2f) == Approx(-0.2f));  // just above: clipped
}

TEST_CASE("projectedTexCoord maps the frustum to the unit square", "[water]") {
    // 90 deg vertical fov: tan(45) = 1, so at depth 5 the frustum spans y in
    // [-5, 5], and with aspect 2 x in [-10, 10]. P[0][0] = 1 / (2 * 1) = 0.5.
    const glm::mat4 proj = glm::perspective(glm::radians(90.0f), 2.0f, 0.1f, 100.0f);
    const glm::mat4 view(1.0f);  // camera at the origin looking along -Z
    const glm::mat4 vp = proj * view;

    REQUIRE(near(water::projectedTexCoord(vp, {0, 0, -5}), {0.5f, 0.5f}));
    REQUIRE(near(water::projectedTexCoord(vp, {0, 0, -50}), {0.5f, 0.5f}));
    // x = 10 at depth 5: clip.x = 0.5 * 10 = 5, w = 5 -> ndc 1 -> u = 1.
    REQUIRE(near(water::projectedTexCoord(vp, {10, 0, -5}), {1.0f, 0.5f}));
    REQUIRE(near(water::projectedTexCoord(vp, {-10, 0, -5}), {0.0f, 0.5f}));
    REQUIRE(near(water::projectedTexCoord(vp, {0, 5, -5}), {0.5f, 1.0f}));
    REQUIRE(near(water::projectedTexCoord(vp, {0, -5, -5}), {0.5f, 0.0f}));
    REQUIRE(near(water::projectedTexCoord(vp, {10, 5, -5}), {1.0f, 1.0f}));
    // Halfway to the right edge: x = 5 at depth 5 -> ndc 0.5 -> u = 0.75.
    REQUIRE(near(water::projectedTexCoord(vp, {5, 0, -5}), {0.75f, 0.5f}));

    // A camera elsewhere: eye (0,10,0) looking at (0,0,-10) -- the view axis.
    const glm::mat4 view2 = glm::lookAt(glm::vec3(0, 10, 0), glm::vec3(0, 0, -10), {0, 1, 0});
    REQUIRE(near(water::projectedTexCoord(proj * view2, {0, 5, -5}), {0.5f, 0.5f}));
}

TEST_CASE("reflection texture is sampled at the same coordinate", "[water]") {
    // A point on the water plane is its own mirror image, so the reflection
    // pass (proj * view * R) draws it at the same screen position as the main
    // pass (proj * view): the water shader can use one coordinate for both.
    const float h = 1.0f;
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.5f, 0.1f, 100.0f);
    const glm::mat4 view = glm::lookAt(glm::vec3(1, 5, 6), glm::vec3(0, 1, 0),
                                       glm::vec3(std::sin(0.3f), std::cos(0.3f), 0));
    const glm::mat4 mainPass = proj * view;
    const glm::mat4 reflectionPass = proj * water::reflectedView(view, h);
    for (const glm::vec3& p : {glm::vec3(0, h, 0), glm::vec3(-2, h, 1), glm::vec3(1.5f, h, -3)}) {
        REQUIRE(near(water::projectedTexCoord(reflectionPass, p),
                     water::projectedTexCoord(mainPass, p)));
    }
}

TEST_CASE("cameraBelowWater", "[water]") {
    REQUIRE(water::cameraBelowWater({0, -0.1f, 0}, 0.0f));
    REQUIRE_FALSE(water::cameraBelowWater({0, 0.1f, 0}, 0.0f));
    REQUIRE_FALSE(water::cameraBelowWater({0, 2.0f, 0}, 2.0f));  // on the plane counts as above
    REQUIRE(water::cameraBelowWater({5, 1.9f, -3}, 2.0f));
}

TEST_CASE("waterScreenRect bounds the projected surface", "[water]") {
    // Looking straight down from (0, 10, 0) with a 90 degree square frustum: the plane y = 0
    // is 10 away, so the view spans x, z in [-10, 10]. A surface of half-width 5 covers the
    // middle half of a 200 x 200 viewport: pixels 50..150 on each axis.
    const glm::mat4 view =
        glm::lookAt(glm::vec3(0, 10, 0), glm::vec3(0, 0, 0), glm::vec3(0, 0, -1));
    const glm::mat4 proj = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
    const water::PixelRect r = water::waterScreenRect(proj * view, 5.0f, 0.0f, 200, 200, 0);
    CHECK(r.x == 50);
    CHECK(r.y == 50);
    CHECK(r.width == 100);
    CHECK(r.height == 100);
    // A margin grows it on every side, within the viewport.
    const water::PixelRect grown = water::waterScreenRect(proj * view, 5.0f, 0.0f, 200, 200, 8);
    CHECK(grown.x == 42);
    CHECK(grown.width == 116);
    // A surface larger than the view is clamped to the viewport.
    const water::PixelRect big = water::waterScreenRect(proj * view, 50.0f, 0.0f, 200, 200, 0);
    CHECK(big.x == 0);
    CHECK(big.width == 200);
    CHECK(big.height == 200);
}

TEST_CASE("waterScreenRect cuts away what is behind the camera", "[water]") {
    // A camera 0.5 above the surface looking along it (-Z), 60 degree vertical field of view,
    // 320 x 180: the surface runs from under the camera (behind it, cut away) to the far edge
    // at z = -4. That edge, 0.5 below the eye at distance 4, is at ndc y = -(0.5/4)/tan 30
    // = -0.21651, pixel row (1 - 0.21651)/2 * 180 = 70.51. Everything nearer lies lower, down
    // past the bottom edge, and the near part spreads past both sides: so with a margin of 4
    // the rectangle is the full width, rows 0 up to ceil(70.51 + 4) = 75.
    const glm::mat4 view =
        glm::lookAt(glm::vec3(0, 0.5f, 0), glm::vec3(0, 0.5f, -1), glm::vec3(0, 1, 0));
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 100.0f);
    const water::PixelRect r = water::waterScreenRect(proj * view, 4.0f, 0.0f, 320, 180, 4);
    CHECK(r.x == 0);
    CHECK(r.y == 0);
    CHECK(r.width == 320);
    CHECK(r.height == 75);
    // Looking away from the surface (it lies entirely behind the camera): nothing to draw.
    const glm::mat4 away =
        glm::lookAt(glm::vec3(0, 0.5f, 10), glm::vec3(0, 0.5f, 11), glm::vec3(0, 1, 0));
    const water::PixelRect none = water::waterScreenRect(proj * away, 4.0f, 0.0f, 320, 180, 4);
    CHECK(none.width * none.height == 0);
}

TEST_CASE("unionRect holds both rectangles; an empty one adds nothing", "[water]") {
    const water::PixelRect a{10, 20, 30, 40};  // x 10..40, y 20..60
    const water::PixelRect b{25, 5, 50, 10};   // x 25..75, y 5..15
    const water::PixelRect u = water::unionRect(a, b);
    CHECK(u.x == 10);
    CHECK(u.y == 5);
    CHECK(u.width == 65);
    CHECK(u.height == 55);
    const water::PixelRect empty{100, 100, 0, 7};
    const water::PixelRect ua = water::unionRect(a, empty);
    CHECK((ua.x == a.x && ua.y == a.y && ua.width == a.width && ua.height == a.height));
    const water::PixelRect ub = water::unionRect(empty, b);
    CHECK((ub.x == b.x && ub.width == b.width));
}
