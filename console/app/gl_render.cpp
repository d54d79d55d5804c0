#define GL_GLEXT_PROTOTYPES 1
#include "console/app/gl_render.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <chrono>
#include <stdexcept>

#include "shared/core/error.hpp"

namespace s2d::console {

void write_png(const Pixels& p, const std::string& path) {
  cv::Mat rgba(p.height, p.width, CV_8UC4, const_cast<std::uint8_t*>(p.rgba.data()));
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr, {cv::IMWRITE_PNG_COMPRESSION, 9});  // screenshots get committed: small
  } catch (const cv::Exception& e) {
    throw ConfigError(fmt::format("{}: cannot write the PNG: {}", path, e.what()));
  }
  if (!ok) throw ConfigError(fmt::format("{}: cannot write the PNG", path));
}

RoiTexture::~RoiTexture() {
  if (tex_) glDeleteTextures(1, &tex_);
}

void* RoiTexture::get(const RoiImage& img) { return get_rgba(img.index, img.width, img.height, img.rgba.data()); }

void* RoiTexture::get_rgba(std::size_t index, int width, int height, const std::uint8_t* rgba) {
  if (!tex_) {
    glGenTextures(1, &tex_);
    glBindTexture(GL_TEXTURE_2D, tex_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  if (index != index_ || source_ != rgba) {
    glBindTexture(GL_TEXTURE_2D, tex_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    index_ = index;
    source_ = rgba;
  }
  return reinterpret_cast<void*>(static_cast<std::uintptr_t>(tex_));
}

Pixels read_pixels(int width, int height) {
  Pixels p;
  p.width = width;
  p.height = height;
  std::vector<std::uint8_t> raw(static_cast<std::size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  p.rgba.resize(raw.size());
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)  // GL's first row is the bottom one
    std::copy_n(raw.data() + static_cast<std::size_t>(height - 1 - y) * row, row, p.rgba.data() + y * row);
  return p;
}

struct HeadlessRenderer::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint fbo = 0, color = 0;
  ImGuiContext* imgui = nullptr;
};

HeadlessRenderer::HeadlessRenderer(int width, int height) : w_(width), h_(height), egl_(std::make_unique<Egl>()) {
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) throw std::runtime_error("EGL: no eglGetPlatformDisplayEXT");
  egl_->display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (egl_->display == EGL_NO_DISPLAY || !eglInitialize(egl_->display, &major, &minor))
    throw std::runtime_error("EGL: cannot initialize the surfaceless display (Mesa)");
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL: cannot bind desktop OpenGL");
  const EGLint cfg_attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                              EGL_ALPHA_SIZE, 8, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg;
  EGLint n = 0;
  if (!eglChooseConfig(egl_->display, cfg_attrs, &cfg, 1, &n) || n < 1)
    throw std::runtime_error("EGL: no 8-bit RGBA OpenGL config");
  const EGLint ctx_attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  egl_->context = eglCreateContext(egl_->display, cfg, EGL_NO_CONTEXT, ctx_attrs);
  if (egl_->context == EGL_NO_CONTEXT) throw std::runtime_error("EGL: cannot create a GL 3.3 core context");
  if (!eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context))
    throw std::runtime_error("EGL: cannot make the context current");
  glGenFramebuffers(1, &egl_->fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, egl_->fbo);
  glGenRenderbuffers(1, &egl_->color);
  glBindRenderbuffer(GL_RENDERBUFFER, egl_->color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w_, h_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, egl_->color);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("GL: the offscreen framebuffer is incomplete");
  IMGUI_CHECKVERSION();
  egl_->imgui = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(w_), static_cast<float>(h_));
  apply_console_style();
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) throw std::runtime_error("ImGui: OpenGL3 backend init failed");
  roi_ = std::make_unique<RoiTexture>();
  services_.texture = [this](const RoiImage& img) { return roi_->get(img); };
  video_ = std::make_unique<RoiTexture>();
  services_.video_texture = [this](const RoiImage& img) { return video_->get(img); };
}

HeadlessRenderer::~HeadlessRenderer() {
  roi_.reset();  // the textures must go while their context is current
  video_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(egl_->imgui);
  glDeleteRenderbuffers(1, &egl_->color);
  glDeleteFramebuffers(1, &egl_->fbo);
  eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(egl_->display, egl_->context);
  eglTerminate(egl_->display);
}

void HeadlessRenderer::frame(AppState& s, double dt_s) {
  frame_with([&] { draw_frame(s, services_); }, dt_s);
}

void HeadlessRenderer::frame_with(const std::function<void()>& draw, double dt_s) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(w_), static_cast<float>(h_));
  io.DeltaTime = static_cast<float>(dt_s > 0 ? dt_s : 1.0 / 60.0);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  draw();
  ImGui::Render();
  const auto t1 = Clock::now();
  vertices_ = static_cast<std::size_t>(ImGui::GetDrawData()->TotalVtxCount);
  glBindFramebuffer(GL_FRAMEBUFFER, egl_->fbo);
  glViewport(0, 0, w_, h_);
  glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], kClearColor[3]);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  build_ms_ = std::chrono::duration<double, std::milli>(t1 - t0).count();
  submit_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
}

void HeadlessRenderer::finish() const { glFinish(); }

Pixels HeadlessRenderer::pixels() const {
  glBindFramebuffer(GL_FRAMEBUFFER, egl_->fbo);
  return read_pixels(w_, h_);
}

}  // namespace s2d::console
