#version 330 core
// The sky box: a cube around the camera, drawn at the far plane (depth 1).
layout(location = 0) in vec3 inPosition;

uniform mat4 view;
uniform mat4 projection;
uniform vec3 cameraPosition;  // the eye of this pass (mirrored, below the water, in the reflection)
uniform float deckY;          // the deck's plane and half width (PoolLayout, set by PoolScene)
uniform float deckHalfWidth;

out vec3 direction;

// How far below the horizon the deck surely hides the sky from `eye`, as a y of the sky box
// (half size 1, so |xz| <= sqrt(2) on it): a ray at least that steep meets the deck's plane
// less than deckHalfWidth - max(|x|, |z|) of the eye away, so inside the deck's square, where
// the deck, or in its opening the walls and the water, lie in front of the sky. The sky drawn
// there would only be depth-tested away, after it was shaded.
// None (-2) from at or below the deck's plane: the mirrored eye, a camera under water.
float deckHidesSkyBelow(vec3 eye) {
    float reach = deckHalfWidth - max(abs(eye.x), abs(eye.z));
    float height = eye.y - deckY;
    if (height <= 0.0 || reach <= 0.0) {
        return -2.0;
    }
    return -sqrt(2.0) * height / reach;
}

void main() {
    direction = inPosition;
    // Rotation only: the sky is infinitely far away.
    vec4 clip = projection * vec4(mat3(view) * inPosition, 1.0);
    gl_Position = clip.xyww;
    // Never clipped where it may be seen (it crosses no surface); where the pass sees it, the
    // water either samples it (the sky in the reflection) or never looks there. Below the
    // deck's horizon it is cut off: linear in the box's y, so an exact plane (PoolScene::drawSky
    // turns the clip distance on for it).
    gl_ClipDistance[0] = inPosition.y - deckHidesSkyBelow(cameraPosition);
}
