#include "chapters/03_noise/noisy_water.hpp"

#include "chapters/03_noise/nrrd.hpp"
#include "common/app/ui.hpp"
#include "common/core/slices.hpp"

#include <cstdio>
#include <string>

namespace water {

void NoisyWater::declare(Params& params) {
    PoolWater::declare(params);
    params.setDefault("passes.insets", "off");
    Param& size = params.addPowerOfTwo("noise.size", &noise_.size, 256, 16, 256,
                                       "W = H = D of the volume (texels)");
    size.uniform = false;
    // The zoom is at most the volume's size: its range follows the size (and a zoom above a
    // new, smaller size comes down with it), so --list-params and the panel show the zoom used.
    size.onChange = [this, &params] { params.setRange("noise.zoom", 1, noise_.size); };
    params.addInt("noise.seed", &noise_.seed, 42, 0, 1000000, "seed of the random stage").uniform =
        false;
    params
        .addPowerOfTwo("noise.zoom", &noise_.zoom, 32, 1, 256,
                       "s of the block and smooth panels, Z of the turbulence (<= noise.size)")
        .uniform = false;
    params.addFloat("noise.slice", &noise_.slice, 0.0f, 0.0f, 1.0f,
                    "which z slice the panels and the water show (0..1 through the volume)");
    params.addFloat("noise.onWater", &noise_.onWater, 0.8f, 0.0f, 1.0f,
                    "how strongly the turbulence brightens and darkens the water");
    params.addFloat("noise.tiles", &noise_.tiles, 1.0f, 0.25f, 4.0f,
                    "how often the volume repeats across the pool");
    params.addBool("noise.panels", &noise_.panels, true, "show the four stage panels").uniform =
        false;
}

void NoisyWater::setup(SetupContext& context) {
    PoolWater::setup(context);
    stages_[0] = &shaders().load("common/fullscreen.vert", "03_noise/stage.frag");
    stages_[1] = &shaders().load("common/fullscreen.vert", "03_noise/stage.frag",
                                 ShaderDefines().set("PANEL_VOLUME", true));
    triangle_.emplace();
    texture_.emplace();
    buildVolume();
    seenRevision_ = params().revision();
}

void NoisyWater::update(const Frame& frame) {
    PoolWater::update(frame);
    if (params().revision() == seenRevision_) {
        return;
    }
    seenRevision_ = params().revision();
    if (noise_.size != built_.size || noise_.seed != built_.seed || zoom() != built_.zoom) {
        buildVolume();
        noiseRebuilt();
    } else if (sliceIndex() != built_.slice) {
        buildSlices();
    }
}

int NoisyWater::sliceIndex() const {
    return water::sliceIndex(noise_.slice, noise_.size);
}

float NoisyWater::sliceCoordinate() const {
    return water::sliceCoordinate(sliceIndex(), noise_.size);
}

// Stage 1 (the lattice the turbulence is streamed from; the 3D texture follows on first use),
// then the panels' slices.
void NoisyWater::buildVolume() {
    const NoiseSize size{noise_.size, noise_.size, noise_.size};
    random_ = RandomLattice(size, static_cast<std::uint32_t>(noise_.seed));
    textureBuilt_ = false;
    built_.size = noise_.size;
    built_.seed = noise_.seed;
    built_.zoom = zoom();
    buildSlices();
}

const Texture& NoisyWater::noiseTexture() const {
    if (!textureBuilt_) {
        texture_->build(random_, zoom());
        textureBuilt_ = true;
    }
    return texture_->texture();
}

void NoisyWater::buildSlices() {
    const int z = sliceIndex();
    const int n = noise_.size;
    slices_[0] = makeSliceTexture(n, n, random_.slice(z));
    slices_[1] = makeSliceTexture(n, n, blockSlice(random_, zoom(), z));
    slices_[2] = makeSliceTexture(n, n, smoothSlice(random_, zoom(), z));
    built_.slice = z;
}

void NoisyWater::exportNoise(const std::string& path) const {
    if (path.empty()) {
        return;
    }
    // The export is floats: the turbulence once more, one slice at a time into the file.
    const TurbulenceSlices turbulence(random_, zoom());
    TurbulenceSlices::Workspace workspace = turbulence.workspace();
    writeNrrd(path, turbulence.size(), static_cast<std::uint32_t>(noise_.seed), zoom(),
              [&](int z, float* slice) { turbulence.compute(z, slice, workspace); });
    std::printf("wrote %s (%dx%dx%d floats, seed %d, zoom %d)\n", path.c_str(), noise_.size,
                noise_.size, noise_.size, noise_.seed, zoom());
}

const Program& NoisyWater::waterProgram(const Frame& /*frame*/) {
    return shaders().load("02_reflection_refraction/water.vert", "03_noise/water.frag",
                          shaderDefines());
}

void NoisyWater::setWaterUniforms(const Program& water, const Frame& frame) const {
    PoolWater::setWaterUniforms(water, frame);
    water.set("sliceCoordinate", sliceCoordinate());
    water.setTexture("noiseVolume", noiseTexture(), kNoiseVolumeUnit);
}

int NoisyWater::insetsY(const Frame& frame) const {
    return noise_.panels ? frame.height - frame.height / 4 - 8 : 8;
}

// The same slice of the four stages side by side along the bottom of the screen.
void NoisyWater::afterWater(const Frame& frame, GpuTimer& timer) {
    PoolWater::afterWater(frame, timer);
    if (!noise_.panels) {
        return;
    }
    auto pass = timer.pass("panels");
    const PanelRow row = panelRow(frame.width, frame.height, 4);
    glDisable(GL_DEPTH_TEST);
    const float size = static_cast<float>(row.size);
    const Texture& volume = noiseTexture();
    for (std::size_t i = 0; i < 4; ++i) {
        const Program& stage = *stages_[i < 3 ? 0 : 1];
        stage.use();
        stage.setTexture("noiseVolume", volume, 1);
        stage.set("sliceImage", 0);
        stage.set("sliceCoordinate", sliceCoordinate());
        stage.set("sizeInPixels", glm::vec2(size, size));
        if (i < 3) {
            slices_[i].bind(0);
        }
        glViewport(row.x[i], row.y, row.size, row.size);
        triangle_->draw();
    }
    glEnable(GL_DEPTH_TEST);
    frame.bindTarget();
}

// The stage's name above each panel, with its z or s when there is room.
void NoisyWater::overlay(const Frame& frame) {
    PoolWater::overlay(frame);
    if (!noise_.panels) {
        return;
    }
    static constexpr std::array<const char*, 4> kNames = {"1 random", "2 block", "3 smooth",
                                                          "4 turbulence"};
    const PanelRow row = panelRow(frame.width, frame.height, 4);
    for (std::size_t i = 0; i < 4; ++i) {
        std::string label = kNames[i];
        if (row.size >= 120) {  // room for the numbers too
            label += i == 0 ? " z=" + std::to_string(sliceIndex())
                            : (i == 3 ? " Z=" : " s=") + std::to_string(zoom());
        } else if (row.size < 80) {
            label = label.substr(0, 1);  // just the stage's number
        }
        drawScreenLabel(static_cast<float>(row.x[i]),
                        static_cast<float>(frame.height - row.y - row.size) - 18.0f, label);
    }
}

PanelRow NoisyWater::rowAbovePanels(const Frame& frame) const {
    PanelRow row = panelRow(frame.width, frame.height, 4);
    if (noise_.panels) {
        row.y += row.size + 24;
    }
    return row;
}

void NoisyWater::drawVolumePanel(const Frame& frame, GpuTimer& timer, const Texture& volume,
                                 float sliceCoordinate) const {
    auto pass = timer.pass("panels");
    const PanelRow row = rowAbovePanels(frame);
    glDisable(GL_DEPTH_TEST);
    const Program& panel = *stages_[1];  // the panel that samples a 3D texture
    panel.use();
    panel.setTexture("noiseVolume", volume, 1);
    panel.set("sliceCoordinate", sliceCoordinate);
    panel.set("sizeInPixels", glm::vec2(static_cast<float>(row.size)));
    glViewport(row.x[3], row.y, row.size, row.size);
    triangle_->draw();
    glEnable(GL_DEPTH_TEST);
    frame.bindTarget();
}

void NoisyWater::labelVolumePanel(const Frame& frame, const std::string& label) const {
    const PanelRow row = rowAbovePanels(frame);
    drawScreenLabel(static_cast<float>(row.x[3]),
                    static_cast<float>(frame.height - row.y - row.size) - 18.0f, label);
}

}  // namespace water
