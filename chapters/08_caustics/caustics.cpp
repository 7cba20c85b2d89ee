#include "chapters/08_caustics/caustics.hpp"

#include "chapters/07_animated_water/underwater_light.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace water {

namespace {

// The y component of the cross product of two vectors in the x-z plane, with x -> z positive.
float horizontalCross(glm::vec2 u, glm::vec2 v) {
    return u.x * v.y - u.y * v.x;
}

glm::vec2 xz(glm::vec3 p) {
    return {p.x, p.z};
}

}  // namespace

float lightBand(float noise, float sharpness) {
    const float s = std::abs(std::sin(glm::two_pi<float>() * noise));
    return std::pow(std::max(1.0f - s, 0.0f), sharpness);
}

float lightBandHalfMaxWidth(float sharpness) {
    // (1 - |sin(2 pi x)|)^s = 1/2  <=>  |sin(2 pi x)| = 1 - 2^(-1/s); the band spans +-x.
    return std::asin(1.0f - std::pow(2.0f, -1.0f / sharpness)) / glm::pi<float>();
}

glm::vec2 bandLookupPosition(glm::vec2 surfacePointXZ, float frequency) {
    return surfacePointXZ * frequency;
}

glm::vec3 addCaustics(glm::vec3 color, float band, float intensity, glm::vec3 tint) {
    return glm::min(color + band * intensity * tint, glm::vec3(1.0f));
}

glm::vec3 projectToPlane(glm::vec3 point, glm::vec3 direction, float planeY) {
    float dy = direction.y;
    if (std::abs(dy) < 1e-6f) {
        dy = dy < 0.0f ? -1e-6f : 1e-6f;
    }
    return point + direction * ((planeY - point.y) / dy);
}

glm::vec3 causticLandingPoint(glm::vec3 surfacePoint, glm::vec3 normal, glm::vec3 toSun,
                              float iorWater, float floorY) {
    return projectToPlane(surfacePoint, refractedSunDirection(toSun, normal, iorWater), floorY);
}

float horizontalTriangleArea(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    return 0.5f * horizontalCross(xz(b) - xz(a), xz(c) - xz(a));
}

float horizontalQuadArea(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    return 0.5f * horizontalCross(xz(c) - xz(a), xz(d) - xz(b));
}

float parallelogramArea(glm::vec2 edgeU, glm::vec2 edgeV) {
    return std::abs(horizontalCross(edgeU, edgeV));
}

float causticBrightness(float surfaceArea, float landedArea, float maxBrightness) {
    const float landed = std::abs(landedArea);
    const float area = std::abs(surfaceArea);
    if (landed * maxBrightness <= area) {
        return maxBrightness;  // at (or near) a focus
    }
    return area / landed;
}

CausticCell causticCell(const std::array<glm::vec3, 4>& surfaceCorners,
                        const std::array<glm::vec3, 4>& refractedDirections, float floorY,
                        float maxBrightness) {
    CausticCell cell;
    for (std::size_t i = 0; i < 4; ++i) {
        cell.landed[i] = projectToPlane(surfaceCorners[i], refractedDirections[i], floorY);
    }
    const auto& s = surfaceCorners;
    const auto& l = cell.landed;
    cell.surfaceArea = horizontalQuadArea(s[0], s[1], s[2], s[3]);
    cell.landedArea = horizontalQuadArea(l[0], l[1], l[2], l[3]);
    cell.brightness = causticBrightness(cell.surfaceArea, cell.landedArea, maxBrightness);
    return cell;
}

CausticNet causticNet(float halfWidth, float floorY, float wallHeight, glm::vec3 direction) {
    return {halfWidth,
            floorY,
            wallHeight,
            {direction.x < 0.0f ? -1.0f : 1.0f, direction.z < 0.0f ? -1.0f : 1.0f}};
}

glm::vec3 firstPoolHit(const CausticNet& net, glm::vec3 point, glm::vec3 direction) {
    // In the mirrored frame the lit walls are at +w: the ray meets them where it goes that way.
    const glm::vec2 along = glm::vec2(direction.x, direction.z) * net.signs;
    const glm::vec2 at = glm::vec2(point.x, point.z) * net.signs;
    float t = (net.floorY - point.y) / std::min(direction.y, -1e-6f);
    for (int axis = 0; axis < 2; ++axis) {
        if (along[axis] > 1e-6f) {
            t = std::min(t, (net.halfWidth - at[axis]) / along[axis]);
        }
    }
    return point + direction * std::max(t, 0.0f);
}

glm::vec2 netPoint(const CausticNet& net, glm::vec3 poolPoint) {
    glm::vec2 p = glm::vec2(poolPoint.x, poolPoint.z) * net.signs;
    const float height = std::max(poolPoint.y - net.floorY, 0.0f);
    // On a lit wall (at +w in the mirrored frame), its height above the floor goes outwards.
    for (int axis = 0; axis < 2; ++axis) {
        if (p[axis] >= net.halfWidth - 1e-4f) {
            p[axis] = net.halfWidth + height;
        }
    }
    return p;
}

float netSide(const CausticNet& net) {
    return 2.0f * net.halfWidth + net.wallHeight;
}

glm::vec2 netTextureCoordinate(const CausticNet& net, glm::vec3 poolPoint) {
    return (netPoint(net, poolPoint) + net.halfWidth) / netSide(net);
}

float flatNetGathering(glm::vec3 normal, glm::vec3 direction) {
    return std::max(glm::dot(normal, -direction), 0.0f) / std::max(-direction.y, 1e-6f);
}

}  // namespace water
