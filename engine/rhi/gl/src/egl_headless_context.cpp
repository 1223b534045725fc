// EGL headless context: Mesa's surfaceless platform first, then the EGL device platform (NVIDIA, no X).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <glad/gl.h>

#include <cstring>
#include <vector>

#include "brume/base/log.hpp"
#include "brume/rhi/gl/debug_output.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/rhi/errors.hpp"

namespace brume::gl {
namespace {

const char* egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error";
  }
}

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// Returns an initialised display, trying surfaceless and then each EGL device.
EGLDisplay open_display(std::string& platform, std::string& why) {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) {
    why = "EGL has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)";
    return EGL_NO_DISPLAY;
  }
  if (has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) {
      platform = "surfaceless";
      return d;
    }
    why += "surfaceless: " + std::string(egl_error_name(eglGetError())) + "; ";
  }
  if (has_extension(client_ext, "EGL_EXT_platform_device")) {
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLint count = 0;
    if (query_devices != nullptr && query_devices(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
      query_devices(count, devices.data(), &count);
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) {
          platform = "device";
          return d;
        }
      }
    }
    why += "device: no EGL device could be initialised; ";
  }
  if (why.empty()) why = "EGL offers neither EGL_MESA_platform_surfaceless nor EGL_EXT_platform_device";
  return EGL_NO_DISPLAY;
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create(const HeadlessContextDesc& desc) {
  std::string platform;
  std::string why;
  EGLDisplay display = open_display(platform, why);
  if (display == EGL_NO_DISPLAY) return make_error(rhi::ErrorCode::gl_context, "EGL headless display: {}", why);

  const char* display_ext = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(display_ext, "EGL_KHR_no_config_context") &&
      !has_extension(display_ext, "EGL_KHR_surfaceless_context")) {
    eglTerminate(display);
    return make_error(rhi::ErrorCode::gl_context, "EGL display ({}) lacks EGL_KHR_surfaceless_context", platform);
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    return make_error(rhi::ErrorCode::gl_context, "eglBindAPI(EGL_OPENGL_API) failed: {}", egl_error_name(eglGetError()));
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(display_ext, "EGL_KHR_no_config_context")) {
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(display, config_attribs, &config, 1, &n) || n == 0) {
      eglTerminate(display);
      return make_error(rhi::ErrorCode::gl_context, "eglChooseConfig found no OpenGL config on the {} display", platform);
    }
  }
  const EGLint context_attribs[] = {
      EGL_CONTEXT_MAJOR_VERSION, desc.major,
      EGL_CONTEXT_MINOR_VERSION, desc.minor,
      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
      EGL_CONTEXT_OPENGL_DEBUG, desc.debug ? EGL_TRUE : EGL_FALSE,
      EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    const EGLint e = eglGetError();
    eglTerminate(display);
    return make_error(rhi::ErrorCode::gl_context, "eglCreateContext for OpenGL {}.{} core failed on the {} display: {}{}",
                      desc.major, desc.minor, platform, egl_error_name(e),
                      e == EGL_BAD_MATCH ? " (the driver does not offer this GL version)" : "");
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    const EGLint e = eglGetError();
    eglDestroyContext(display, context);
    eglTerminate(display);
    return make_error(rhi::ErrorCode::gl_context, "eglMakeCurrent failed: {}", egl_error_name(e));
  }
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress));
  if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < desc.major * 10 + desc.minor) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    eglTerminate(display);
    return make_error(rhi::ErrorCode::gl_context, "glad could not load OpenGL {}.{} core entry points (got {}.{})", desc.major,
                      desc.minor, GLAD_VERSION_MAJOR(version), GLAD_VERSION_MINOR(version));
  }
  auto ctx = std::unique_ptr<HeadlessContext>(new HeadlessContext());
  ctx->display_ = display;
  ctx->context_ = context;
  ctx->platform_ = platform;
  ctx->renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  ctx->version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (desc.debug) install_debug_output();
  BRUME_LOG_DEBUG("EGL {} context: {} / {}", platform, ctx->renderer_, ctx->version_);
  return ctx;
}

HeadlessContext::~HeadlessContext() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  // eglTerminate is deliberately not called: Mesa's display is shared process-wide and terminating
  // it leaks 112 bytes that LeakSanitizer reports (TOOLCHAIN.md pitfall 7). The OS reclaims it at exit.
}

void HeadlessContext::make_current() { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_); }
void HeadlessContext::release_current() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace brume::gl
