// The same renderer in a real window: GLFW (GLX under Xvfb) gives the picture the off-screen OSMesa context gives,
// within the golden tolerance — the loader takes each context's getProcAddress, so one binary draws in both.
// ctest runs this under xvfb-run; without a display it skips, saying so.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "arsurf_test/golden.h"
#include "render_fixture.h"

namespace arsurf::test {
namespace {

TEST(Window, DrawsTheSamePictureAsOffscreen) {
  const RoomFixture& f = room();
  auto view = render::parseViews("labels,outlines,frames");
  ASSERT_TRUE(view.ok());
  view->pointSizePx = 3.0f;
  constexpr int w = 480, h = 360;

  // Off screen first (OSMesa); the renderer and context are gone before the window's GL is loaded.
  const core::Image offscreen = renderOffscreen(f.scene, goldenCamera(), view.value(), w, h);
  ASSERT_EQ(offscreen.width, static_cast<std::uint32_t>(w));

  if (!glfwInit()) GTEST_SKIP() << "no display for a GLFW window (run under xvfb-run, as ctest does)";
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(w, h, "arsurf window test", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    GTEST_SKIP() << "the display gives no OpenGL 3.3 core window";
  }
  glfwMakeContextCurrent(window);
  core::Image shown;
  {
    auto renderer = render::Renderer::create(reinterpret_cast<render::GlProcLoader>(&glfwGetProcAddress));
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    std::printf("window GL_RENDERER: %s\n", renderer.value()->glRenderer().c_str());
    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(window, &fbw, &fbh);
    ASSERT_EQ(fbw, w);
    ASSERT_EQ(fbh, h);
    renderer.value()->setScene(f.scene);
    ASSERT_TRUE(renderer.value()->draw(goldenCamera(), view.value(), w, h).ok());
    renderer.value()->blitTo(0, 0, 0, w, h);
    shown = render::Renderer::readWindow(w, h);  // what the window shows, read back before the swap
    glfwSwapBuffers(window);
  }
  glfwDestroyWindow(window);
  glfwTerminate();

  const ImageDiff d = compareImages(shown, offscreen, GoldenTolerance{}.channel);
  ASSERT_FALSE(d.sizeMismatch);
  std::printf("window vs off screen: %zu of %zu pixels differ by more than %d (largest difference %d)\n", d.failing,
              d.total, GoldenTolerance{}.channel, d.maxDelta);
  EXPECT_LE(d.share(), GoldenTolerance{}.failingShare)
      << d.failing << " of " << d.total << " pixels differ between the window and off screen (largest "
      << d.maxDelta << ")";
}

}  // namespace
}  // namespace arsurf::test
