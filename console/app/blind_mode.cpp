// `s2d-console --blind`: the blind coder's console, in a window (GLFW) or headless (EGL, a script on
// simulated time: frame k at k/60 s). Playback advances by each frame's time, so the video plays at
// real time in the window and repeatably headless.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <iostream>
#include <thread>

#include "console/app/blind_actions.hpp"
#include "console/app/blind_frame.hpp"
#include "console/app/blind_script.hpp"
#include "console/app/gl_render.hpp"
#include "console/app/run_modes.hpp"

namespace s2d::console {
namespace {

constexpr double kFrameDt_s = 1.0 / 60.0;
constexpr int kSettleFrames = 3;          // ImGui sizes windows over its first frames
constexpr int kMaxFrames = 60 * 60 * 10;  // a script longer than 10 simulated minutes is refused

int run_blind_headless(BlindSession& s, const ConsoleOptions& o, std::optional<BlindScriptRunner> script) {
  HeadlessRenderer r(o.width, o.height);
  BlindServices sv{[&](const BlindImage& im) { return r.texture_rgba(im.index, im.width, im.height, im.rgba.data()); }};
  const auto draw = [&] {
    BlindActions act;
    r.frame_with([&] { act = draw_blind_frame(s.view, sv, s.report); }, kFrameDt_s);
    apply_blind_actions(s, act);
  };
  const auto shot = [&](const std::string& path) {
    for (int i = 0; i < kSettleFrames; ++i) draw();
    write_png(r.pixels(), path);
    std::cout << "s2d-console: wrote " << path << "\n";
  };
  if (script) {
    for (int frame = 0; !s.view.quit && !script->done(); ++frame) {
      if (frame > kMaxFrames) throw std::runtime_error("--actions: the script runs past 10 minutes");
      script->run_due(s, frame * kFrameDt_s, shot);
      if (s.view.quit) break;
      draw();
      tick_blind(s, kFrameDt_s);
    }
  }
  if (!o.screenshot.empty()) shot(o.screenshot);
  return 0;
}

int run_blind_window(BlindSession& s, const ConsoleOptions& o, std::optional<BlindScriptRunner> script) {
  if (!glfwInit())
    throw std::runtime_error("cannot open a window (no display?); use --headless --screenshot OUT.png");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* win = glfwCreateWindow(o.width, o.height, "s2d-console: blind coding", nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    throw std::runtime_error("cannot create a GL 3.3 core window");
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  apply_console_style();
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  {
    RoiTexture tex;
    BlindServices sv{[&](const BlindImage& im) { return tex.get_rgba(im.index, im.width, im.height, im.rgba.data()); }};
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto last = t0, next = t0;
    bool shot_pending = false;
    std::string shot_path;
    while (!glfwWindowShouldClose(win) && !s.view.quit) {
      glfwPollEvents();
      const auto now = Clock::now();
      tick_blind(s, std::chrono::duration<double>(now - last).count());  // real time since the last frame
      last = now;
      if (script)
        script->run_due(s, std::chrono::duration<double>(now - t0).count(), [&](const std::string& path) {
          shot_pending = true;
          shot_path = path;
        });
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      const BlindActions act = draw_blind_frame(s.view, sv, s.report);
      ImGui::Render();
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(win, &fw, &fh);
      glViewport(0, 0, fw, fh);
      glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], kClearColor[3]);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (shot_pending) {
        write_png(read_pixels(fw, fh), shot_path);
        std::cout << "s2d-console: wrote " << shot_path << "\n";
        shot_pending = false;
      }
      glfwSwapBuffers(win);
      apply_blind_actions(s, act);
      next += std::chrono::microseconds(static_cast<long>(kFrameDt_s * 1e6));
      if (const auto n = Clock::now(); next > n)
        std::this_thread::sleep_until(next);
      else
        next = n;
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  glfwTerminate();
  return 0;
}

}  // namespace

int run_blind(const ConsoleOptions& o) {
  std::optional<BlindScriptRunner> script;
  if (!o.actions.empty()) script.emplace(load_blind_script(o.actions));
  BlindSession s = open_blind(o.db, o.coder, o.campaign);
  return o.headless ? run_blind_headless(s, o, std::move(script)) : run_blind_window(s, o, std::move(script));
}

}  // namespace s2d::console
