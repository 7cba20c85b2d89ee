// Linear light and display values. Light adds and scales in linear radiance; a display shows
// sRGB-encoded values, which spend more of their 8 bits on the darks (docs/01_ads_lighting.md).
// Colour textures and colour parameters are display values: they are decoded to linear before
// lighting uses them, and the frame is encoded once at the end (common/app/frame_target.hpp).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>

namespace water {

// How a texture's or an image's values are meant: as they are (data, or linear light), or as
// sRGB-encoded display colours (sampling decodes them; a mip level averages them decoded).
enum class ColorSpace { Linear, Srgb };

// The sRGB transfer function (IEC 61966-2-1), for values in [0, 1] (clamped).
float linearFromSrgb(float display);
float srgbFromLinear(float linear);
glm::vec3 linearFromSrgb(glm::vec3 display);

// A display byte decoded to linear light, by table (the exact 256 values).
float linearFromSrgbByte(std::uint8_t display);
// Linear light encoded to the nearest display byte.
std::uint8_t srgbByteFromLinear(float linear);

// A colour parameter as the light it stands for. A colour parameter is a display colour: the
// 8-bit colour the panel's picker shows (each channel round(255 v), halves up, as ImGui
// rounds). Each channel is that byte, decoded, so the frame's encoding gives the byte back
// exactly (0.5 shows as 128 on the picker, and in the frame).
glm::vec3 linearFromDisplayColor(glm::vec3 display);

}  // namespace water
