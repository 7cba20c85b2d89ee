// The GL wrappers on the real driver: framebuffers that follow the window size, textures.
#include "common/gl/gl_objects.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <stdexcept>
#include <vector>

using namespace water;

namespace {
glm::ivec2 textureSize(const Texture& texture) {
    glBindTexture(GL_TEXTURE_2D, texture.id());
    GLint width = 0;
    GLint height = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &height);
    return {width, height};
}
}  // namespace

TEST_CASE("a framebuffer follows the size it is given", "[gl][framebuffer]") {
    test::requireGlContext();
    Framebuffer fb(GL_RGBA8);
    fb.resize(640, 360);
    CHECK(textureSize(fb.color()) == glm::ivec2(640, 360));
    const GLuint first = fb.color().id();

    fb.resize(640, 360);  // same size: nothing is reallocated
    CHECK(fb.color().id() == first);

    fb.resize(1920, 1080, 0.5f);  // the reflection's lower resolution
    CHECK(fb.width() == 960);
    CHECK(fb.height() == 540);
    CHECK(textureSize(fb.color()) == glm::ivec2(960, 540));

    fb.resize(0, 0);  // a minimised window: still a valid 1x1 target
    CHECK(textureSize(fb.color()) == glm::ivec2(1, 1));
    fb.bind();
    CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    unsigned char pixel[4] = {};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    CHECK(int{pixel[0]} == 64);   // 0.25 * 255 = 63.75, rounded
    CHECK(int{pixel[2]} == 191);  // 0.75 * 255 = 191.25
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("GL handles move and free their object once", "[gl][framebuffer]") {
    test::requireGlContext();
    Buffer a = makeBuffer();
    const GLuint id = a.id();
    glBindBuffer(GL_ARRAY_BUFFER, id);  // a name becomes a buffer when first bound
    CHECK(glIsBuffer(id) == GL_TRUE);
    Buffer b = std::move(a);
    CHECK(b.id() == id);
    CHECK_FALSE(a);  // NOLINT(bugprone-use-after-move): the moved-from handle is empty
    b.reset();
    CHECK(glIsBuffer(id) == GL_FALSE);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("a framebuffer can keep its depth in a texture shaders read", "[gl][framebuffer]") {
    test::requireGlContext();
    Framebuffer plain(GL_RGBA8);
    plain.resize(8, 8);
    CHECK_FALSE(plain.depthTexture());  // a renderbuffer: nothing to read

    Framebuffer fb(GL_RGBA8, Framebuffer::Depth::Texture);
    fb.resize(8, 4);
    REQUIRE(fb.depthTexture());
    CHECK(textureSize(fb.depthTexture()) == glm::ivec2(8, 4));
    fb.bind();
    CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::vector<float> depth(8 * 4, -1.0f);
    glBindTexture(GL_TEXTURE_2D, fb.depthTexture().id());
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    for (float d : depth) {
        CHECK(d == Approx(0.25f).margin(1e-6));  // 24 bits: 0.25 is exact
    }
    fb.resize(16, 16);  // follows the size like the colour
    CHECK(textureSize(fb.depthTexture()) == glm::ivec2(16, 16));
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("a mipmapped texture holds the CPU's mip chain, level by level", "[gl][texture]") {
    test::requireGlContext();
    // 8x4 RGBA: levels 8x4, 4x2, 2x1, 1x1.
    Image image{8, 4, 4, {}};
    for (int i = 0; i < 8 * 4 * 4; ++i) {
        image.pixels.push_back(static_cast<std::uint8_t>((i * 37) % 251));
    }
    const Texture texture = makeMipmappedTexture(image, ColorSpace::Linear);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    Image level = image;
    for (GLint index = 0; index < 4; ++index) {
        GLint width = 0;
        GLint height = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, index, GL_TEXTURE_WIDTH, &width);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, index, GL_TEXTURE_HEIGHT, &height);
        REQUIRE(width == level.width);
        REQUIRE(height == level.height);
        std::vector<std::uint8_t> stored(level.pixels.size());
        glGetTexImage(GL_TEXTURE_2D, index, GL_RGBA, GL_UNSIGNED_BYTE, stored.data());
        CHECK(stored == level.pixels);
        if (index < 3) {
            level = halveImage(level);
        }
    }
    GLint minFilter = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &minFilter);
    CHECK(minFilter == GL_LINEAR_MIPMAP_NEAREST);
    CHECK_THROWS_AS(
        makeMipmappedTexture(Image{4, 4, 3, std::vector<std::uint8_t>(48)}, ColorSpace::Linear),
        std::invalid_argument);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("a colour copy keeps the bytes of an sRGB picture, by either way", "[gl][framebuffer]") {
    test::requireGlContext();
    Framebuffer picture(GL_SRGB8_ALPHA8);
    picture.resize(4, 2);
    std::vector<std::uint8_t> bytes;
    for (int i = 0; i < 4 * 2 * 4; ++i) {
        bytes.push_back(static_cast<std::uint8_t>((i * 53) % 256));
    }
    glBindTexture(GL_TEXTURE_2D, picture.color().id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    glEnable(GL_FRAMEBUFFER_SRGB);  // the blit turns it off for itself, and back on
    for (const ByteCopy how : {ByteCopy::Fastest, ByteCopy::Blit}) {
        Framebuffer copy(GL_RGBA8);
        copy.resize(4, 2);
        copyColorBytes(picture, copy, how);
        std::vector<std::uint8_t> copied(bytes.size());
        glBindTexture(GL_TEXTURE_2D, copy.color().id());
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, copied.data());
        CHECK(copied == bytes);
    }
    CHECK(glIsEnabled(GL_FRAMEBUFFER_SRGB) == GL_TRUE);
    glDisable(GL_FRAMEBUFFER_SRGB);
    CHECK(glGetError() == GL_NO_ERROR);
}
