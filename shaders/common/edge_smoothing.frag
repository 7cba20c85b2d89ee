#version 330 core
// Anti-aliasing after the frame is drawn (common/gl/edge_smoothing.hpp), in the manner of
// FXAA: where the brightness jumps, find the edge's direction and how far along it the step
// of the staircase lies, and mix the pixel with its neighbour across the edge by the share of
// it the true edge would cover. Two passes of this file:
//   FIND_EDGES 1: marks the pixels whose neighbours differ enough (a stencil of 1; the rest are
//                 discarded), five fetches for every pixel;
//   FIND_EDGES 0: smooths the marked pixels only (the stencil test skips the others).
// `picture` holds the frame's encoded bytes (display values), so brightness is compared as
// the eye sees it; the mix itself is made in linear light.
#include "common/color_space.glsl"

#ifndef FIND_EDGES
#define FIND_EDGES 0
#endif
#ifndef TARGET_ENCODES
#define TARGET_ENCODES 0
#endif
uniform sampler2D picture;
out vec4 fragColor;

const float kMinContrast = 1.0 / 12.0;      // below this no edge, however dark
const float kRelativeContrast = 1.0 / 8.0;  // of the brightest of the five
const int kSteps = 4;
const int kStep[kSteps] = int[](1, 2, 4, 8);  // the search along the edge
const float kBeyond = 12.0;                   // the distance when no end was found

vec3 at(ivec2 p) {
#if FIND_EDGES
    return texelFetch(picture, p, 0).rgb;  // within the picture: the pass leaves out its sides
#else
    // Past the picture's sides, the pixel at the side (as a clamped lookup would give).
    return texelFetch(picture, clamp(p, ivec2(0), textureSize(picture, 0) - 1), 0).rgb;
#endif
}
float luma(vec3 c) {
    return dot(c, vec3(0.299, 0.587, 0.114));
}
float lumaAt(ivec2 p) {
    return luma(at(p));
}
bool isEdge(float lc, float ln, float ls, float le, float lw) {
    float lo = min(lc, min(min(ln, ls), min(le, lw)));
    float hi = max(lc, max(max(ln, ls), max(le, lw)));
    return hi - lo >= max(kMinContrast, hi * kRelativeContrast);
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 c = at(p);
    vec3 n = at(p + ivec2(0, 1)), s = at(p + ivec2(0, -1));
    vec3 e = at(p + ivec2(1, 0)), w = at(p + ivec2(-1, 0));
    float lc = luma(c), ln = luma(n), ls = luma(s), le = luma(e), lw = luma(w);
#if FIND_EDGES
    if (!isEdge(lc, ln, ls, le, lw)) {
        discard;
    }
    fragColor = vec4(0.0);
#else
    float lnw = lumaAt(p + ivec2(-1, 1)), lne = lumaAt(p + ivec2(1, 1));
    float lsw = lumaAt(p + ivec2(-1, -1)), lse = lumaAt(p + ivec2(1, -1));
    // An edge that runs along x changes the brightness along y (and the other way round).
    float acrossY = abs(lnw - 2.0 * ln + lne) + 2.0 * abs(lw - 2.0 * lc + le) + abs(lsw - 2.0 * ls + lse);
    float acrossX = abs(lnw - 2.0 * lw + lsw) + 2.0 * abs(ln - 2.0 * lc + ls) + abs(lne - 2.0 * le + lse);
    bool alongX = acrossY >= acrossX;
    // The neighbour across the edge: the one of the two that differs more.
    float lBefore = alongX ? ls : lw;
    float lAfter = alongX ? ln : le;
    bool after = abs(lAfter - lc) >= abs(lBefore - lc);
    float lAcross = after ? lAfter : lBefore;
    vec3 across = alongX ? (after ? n : s) : (after ? e : w);
    ivec2 toAcross = (alongX ? ivec2(0, 1) : ivec2(1, 0)) * (after ? 1 : -1);
    ivec2 along = alongX ? ivec2(1, 0) : ivec2(0, 1);

    // Walk along the edge both ways, on the line between the pixel and its neighbour across:
    // the edge ends where that line's brightness leaves the edge's middle by a quarter of the
    // step. Each way, the first step where it does.
    float middle = 0.5 * (lc + lAcross);
    float threshold = 0.25 * abs(lAcross - lc);
    float distancePlus = kBeyond, distanceMinus = kBeyond;
    float endPlus = 0.0, endMinus = 0.0;
    for (int i = kSteps - 1; i >= 0; --i) {  // backwards: the nearest end is the one kept
        ivec2 k = along * kStep[i];
        float plus = 0.5 * (lumaAt(p + k) + lumaAt(p + k + toAcross)) - middle;
        float minus = 0.5 * (lumaAt(p - k) + lumaAt(p - k + toAcross)) - middle;
        if (abs(plus) >= threshold) {
            distancePlus = float(kStep[i]);
            endPlus = plus;
        }
        if (abs(minus) >= threshold) {
            distanceMinus = float(kStep[i]);
            endMinus = minus;
        }
    }
    // The nearer end decides: if the line there turns to the pixel's own side, the pixel lies
    // under the step, covered by the neighbour's side by up to a half, least in the middle of
    // the run between the two ends.
    bool plusNearer = distancePlus < distanceMinus;
    float end = plusNearer ? endPlus : endMinus;
    bool underTheStep = (end < 0.0) != (lc - middle < 0.0);
    float run = min(distancePlus, distanceMinus) / (distancePlus + distanceMinus);
    float alongEdge = underTheStep ? 0.5 - run : 0.0;

    // A detail smaller than a pixel (a thin line, a corner): how far the pixel stands out from
    // its neighbours' mean, smoothed.
    float mean = (2.0 * (ln + ls + le + lw) + (lnw + lne + lsw + lse)) / 12.0;
    float lo = min(lc, min(min(ln, ls), min(le, lw)));
    float hi = max(lc, max(max(ln, ls), max(le, lw)));
    float standsOut = clamp(abs(mean - lc) / max(hi - lo, 1e-4), 0.0, 1.0);
    standsOut = standsOut * standsOut * (3.0 - 2.0 * standsOut);
    float subpixel = standsOut * standsOut * 0.75;

    float share = max(alongEdge, subpixel);
    vec3 mixed = mix(linearFromSrgb(c), linearFromSrgb(across), share);
#if TARGET_ENCODES  // the browser's sRGB target encodes what it is given (edge_smoothing.cpp)
    fragColor = vec4(mixed, 1.0);
#else
    fragColor = vec4(srgbFromLinear(mixed), 1.0);
#endif
#endif
}
