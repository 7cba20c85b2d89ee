// The noise volume's 3D texture: storage made once per size, filled with halves slab by slab.
#include "chapters/03_noise/noise_texture.hpp"

#include <cstdint>

namespace water {

namespace {

// Binds `texture` and gives it GL_R16F storage of `size`. Storage only: the driver allocates
// it here and its pages arrive with the first upload.
void allocateStorage(const Texture& texture, NoiseSize size) {
    glBindTexture(GL_TEXTURE_3D, texture.id());
    glTexImage3D(GL_TEXTURE_3D, 0, GL_R16F, size.width, size.height, size.depth, 0, GL_RED,
                 GL_HALF_FLOAT, nullptr);
    texture.setSampling(GL_LINEAR, GL_REPEAT);
}

// Rows of halves are 2-byte aligned; the previous alignment comes back afterwards, so that an
// upload made later (this one may happen in the middle of a frame) reads its rows as before.
class HalfRowsUnpacked {
  public:
    HalfRowsUnpacked() {
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &previous_);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    }
    ~HalfRowsUnpacked() { glPixelStorei(GL_UNPACK_ALIGNMENT, previous_); }
    HalfRowsUnpacked(const HalfRowsUnpacked&) = delete;
    HalfRowsUnpacked& operator=(const HalfRowsUnpacked&) = delete;

  private:
    GLint previous_ = 4;
};

// Hands each slab of halves to the bound 3D texture. Runs on the calling thread (the one with
// the GL context), which streamHalfSlabs guarantees.
HalfSlabConsumer uploadTo(NoiseSize size) {
    return [size](int z0, int depth, const std::uint16_t* halves) {
        glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z0, size.width, size.height, depth, GL_RED,
                        GL_HALF_FLOAT, halves);
    };
}

// Converts the stored volume to halves slab by slab (on all threads) into the bound texture.
void uploadVolume(const NoiseVolume& volume) {
    const HalfRowsUnpacked unpack;
    streamHalfSlabs(
        volume.size(),
        [&](int z, int /*worker*/, float* /*scratch*/) {
            return volume.values.data() + sliceTexels(volume.size()) * static_cast<std::size_t>(z);
        },
        uploadTo(volume.size()));
}

}  // namespace

Texture makeNoiseTexture(const NoiseVolume& volume) {
    checkNoiseVolume(volume);
    Texture texture(GL_TEXTURE_3D);
    allocateStorage(texture, volume.size());
    uploadVolume(volume);
    return texture;
}

NoiseTexture::NoiseTexture() : texture_(GL_TEXTURE_3D) {}

void NoiseTexture::prepare(NoiseSize size) {
    if (size.width != size_.width || size.height != size_.height || size.depth != size_.depth) {
        allocateStorage(texture_, size);
        size_ = size;
    } else {
        // The same storage again: a rebuild only copies into memory the driver already has.
        glBindTexture(GL_TEXTURE_3D, texture_.id());
    }
}

void NoiseTexture::build(const RandomLattice& random, int zoom, const SliceFinish& finish) {
    const TurbulenceSlices slices(random, zoom);  // checks the zoom before any GL call
    prepare(random.size());
    const HalfRowsUnpacked unpack;
    streamTurbulenceHalves(slices, uploadTo(size_), finish);
}

void NoiseTexture::upload(const NoiseVolume& volume) {
    checkNoiseVolume(volume);
    prepare(volume.size());
    uploadVolume(volume);
}

Texture makeSliceTexture(int width, int height, const std::vector<float>& values) {
    Texture texture = makeTexture2D(width, height, 1, values.data(), GL_FLOAT);
    texture.setSampling(GL_NEAREST, GL_REPEAT);
    return texture;
}

}  // namespace water
