// The driver's frame limits: which limit refuses a size, and that this driver renders every
// size the command line accepts.
#include "common/core/cli.hpp"
#include "common/gl/frame_limits.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>

using namespace water;

TEST_CASE("a frame larger than a driver limit is refused, naming the limit", "[gl][limits]") {
    const DriverLimits small{4096, 8192, 8192, 8192};
    CHECK(frameSizeRefusal(4096, 4096, small).empty());
    CHECK(frameSizeRefusal(1, 1, small).empty());
    CHECK(frameSizeRefusal(4097, 10, small) ==
          "this OpenGL driver cannot render a frame of 4097x10: its GL_MAX_TEXTURE_SIZE is 4096 "
          "(choose a smaller --size)");
    CHECK_THAT(frameSizeRefusal(10, 4097, small), Catch::Contains("GL_MAX_TEXTURE_SIZE is 4096"));
    const DriverLimits depth{8192, 2048, 8192, 8192};
    CHECK_THAT(frameSizeRefusal(3000, 10, depth),
               Catch::Contains("GL_MAX_RENDERBUFFER_SIZE is 2048"));
    const DriverLimits viewport{16384, 16384, 4000, 8000};
    CHECK_THAT(frameSizeRefusal(5000, 100, viewport),
               Catch::Contains("GL_MAX_VIEWPORT_DIMS width is 4000"));
    CHECK_THAT(frameSizeRefusal(100, 9000, viewport),
               Catch::Contains("GL_MAX_VIEWPORT_DIMS height is 8000"));
    CHECK(frameSizeRefusal(4000, 8000, viewport).empty());
}

TEST_CASE("this driver renders the largest frames the command line accepts", "[gl][limits]") {
    test::requireGlContext();
    const DriverLimits limits = queryDriverLimits();
    INFO("GL_MAX_TEXTURE_SIZE " << limits.maxTextureSize << ", GL_MAX_RENDERBUFFER_SIZE "
                                << limits.maxRenderbufferSize << ", GL_MAX_VIEWPORT_DIMS "
                                << limits.maxViewportWidth << "x" << limits.maxViewportHeight);
    // OpenGL 3.3 guarantees 1024; llvmpipe and desktop GPUs give at least 8192.
    CHECK(limits.maxTextureSize >= 1024);
    const int longest = kMaxFrameSide;
    const int shortest = static_cast<int>(kMaxFramePixels / kMaxFrameSide);
    CHECK(frameSizeRefusal(longest, shortest, limits).empty());
    CHECK(frameSizeRefusal(shortest, longest, limits).empty());
}
