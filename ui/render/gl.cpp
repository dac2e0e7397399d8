#include "render/gl.hpp"

#include <cstring>

extern "C" {
PFNGLACTIVETEXTUREPROC sm_glActiveTexture = nullptr;
PFNGLATTACHSHADERPROC sm_glAttachShader = nullptr;
PFNGLBINDBUFFERPROC sm_glBindBuffer = nullptr;
PFNGLBINDFRAMEBUFFERPROC sm_glBindFramebuffer = nullptr;
PFNGLBINDRENDERBUFFERPROC sm_glBindRenderbuffer = nullptr;
PFNGLBINDSAMPLERPROC sm_glBindSampler = nullptr;
PFNGLBINDTEXTUREPROC sm_glBindTexture = nullptr;
PFNGLBINDVERTEXARRAYPROC sm_glBindVertexArray = nullptr;
PFNGLBLENDEQUATIONPROC sm_glBlendEquation = nullptr;
PFNGLBLENDEQUATIONSEPARATEPROC sm_glBlendEquationSeparate = nullptr;
PFNGLBLENDFUNCPROC sm_glBlendFunc = nullptr;
PFNGLBLENDFUNCSEPARATEPROC sm_glBlendFuncSeparate = nullptr;
PFNGLBLITFRAMEBUFFERPROC sm_glBlitFramebuffer = nullptr;
PFNGLBUFFERDATAPROC sm_glBufferData = nullptr;
PFNGLBUFFERSUBDATAPROC sm_glBufferSubData = nullptr;
PFNGLCHECKFRAMEBUFFERSTATUSPROC sm_glCheckFramebufferStatus = nullptr;
PFNGLCLEARPROC sm_glClear = nullptr;
PFNGLCLEARCOLORPROC sm_glClearColor = nullptr;
PFNGLCLIPCONTROLPROC sm_glClipControl = nullptr;
PFNGLCOMPILESHADERPROC sm_glCompileShader = nullptr;
PFNGLCREATEPROGRAMPROC sm_glCreateProgram = nullptr;
PFNGLCREATESHADERPROC sm_glCreateShader = nullptr;
PFNGLCULLFACEPROC sm_glCullFace = nullptr;
PFNGLDELETEBUFFERSPROC sm_glDeleteBuffers = nullptr;
PFNGLDELETEFRAMEBUFFERSPROC sm_glDeleteFramebuffers = nullptr;
PFNGLDELETEPROGRAMPROC sm_glDeleteProgram = nullptr;
PFNGLDELETERENDERBUFFERSPROC sm_glDeleteRenderbuffers = nullptr;
PFNGLDELETESHADERPROC sm_glDeleteShader = nullptr;
PFNGLDELETETEXTURESPROC sm_glDeleteTextures = nullptr;
PFNGLDELETEVERTEXARRAYSPROC sm_glDeleteVertexArrays = nullptr;
PFNGLDEPTHFUNCPROC sm_glDepthFunc = nullptr;
PFNGLDEPTHMASKPROC sm_glDepthMask = nullptr;
PFNGLDETACHSHADERPROC sm_glDetachShader = nullptr;
PFNGLDISABLEPROC sm_glDisable = nullptr;
PFNGLDISABLEVERTEXATTRIBARRAYPROC sm_glDisableVertexAttribArray = nullptr;
PFNGLDRAWARRAYSPROC sm_glDrawArrays = nullptr;
PFNGLDRAWELEMENTSPROC sm_glDrawElements = nullptr;
PFNGLDRAWELEMENTSBASEVERTEXPROC sm_glDrawElementsBaseVertex = nullptr;
PFNGLENABLEPROC sm_glEnable = nullptr;
PFNGLENABLEVERTEXATTRIBARRAYPROC sm_glEnableVertexAttribArray = nullptr;
PFNGLFINISHPROC sm_glFinish = nullptr;
PFNGLFLUSHPROC sm_glFlush = nullptr;
PFNGLFRAMEBUFFERRENDERBUFFERPROC sm_glFramebufferRenderbuffer = nullptr;
PFNGLGENBUFFERSPROC sm_glGenBuffers = nullptr;
PFNGLGENFRAMEBUFFERSPROC sm_glGenFramebuffers = nullptr;
PFNGLGENRENDERBUFFERSPROC sm_glGenRenderbuffers = nullptr;
PFNGLGENTEXTURESPROC sm_glGenTextures = nullptr;
PFNGLGENVERTEXARRAYSPROC sm_glGenVertexArrays = nullptr;
PFNGLGETATTRIBLOCATIONPROC sm_glGetAttribLocation = nullptr;
PFNGLGETERRORPROC sm_glGetError = nullptr;
PFNGLGETINTEGERVPROC sm_glGetIntegerv = nullptr;
PFNGLGETPROGRAMINFOLOGPROC sm_glGetProgramInfoLog = nullptr;
PFNGLGETPROGRAMIVPROC sm_glGetProgramiv = nullptr;
PFNGLGETSHADERINFOLOGPROC sm_glGetShaderInfoLog = nullptr;
PFNGLGETSHADERIVPROC sm_glGetShaderiv = nullptr;
PFNGLGETSTRINGPROC sm_glGetString = nullptr;
PFNGLGETSTRINGIPROC sm_glGetStringi = nullptr;
PFNGLGETUNIFORMLOCATIONPROC sm_glGetUniformLocation = nullptr;
PFNGLISENABLEDPROC sm_glIsEnabled = nullptr;
PFNGLLINEWIDTHPROC sm_glLineWidth = nullptr;
PFNGLLINKPROGRAMPROC sm_glLinkProgram = nullptr;
PFNGLPIXELSTOREIPROC sm_glPixelStorei = nullptr;
PFNGLPOLYGONMODEPROC sm_glPolygonMode = nullptr;
PFNGLPOLYGONOFFSETPROC sm_glPolygonOffset = nullptr;
PFNGLREADBUFFERPROC sm_glReadBuffer = nullptr;
PFNGLREADPIXELSPROC sm_glReadPixels = nullptr;
PFNGLRENDERBUFFERSTORAGEPROC sm_glRenderbufferStorage = nullptr;
PFNGLSCISSORPROC sm_glScissor = nullptr;
PFNGLSHADERSOURCEPROC sm_glShaderSource = nullptr;
PFNGLTEXIMAGE2DPROC sm_glTexImage2D = nullptr;
PFNGLTEXPARAMETERIPROC sm_glTexParameteri = nullptr;
PFNGLUNIFORM1FPROC sm_glUniform1f = nullptr;
PFNGLUNIFORM1IPROC sm_glUniform1i = nullptr;
PFNGLUNIFORM2FPROC sm_glUniform2f = nullptr;
PFNGLUNIFORM3FPROC sm_glUniform3f = nullptr;
PFNGLUNIFORM3FVPROC sm_glUniform3fv = nullptr;
PFNGLUNIFORM4FPROC sm_glUniform4f = nullptr;
PFNGLUNIFORM4FVPROC sm_glUniform4fv = nullptr;
PFNGLUNIFORMMATRIX4FVPROC sm_glUniformMatrix4fv = nullptr;
PFNGLUSEPROGRAMPROC sm_glUseProgram = nullptr;
PFNGLVERTEXATTRIBIPOINTERPROC sm_glVertexAttribIPointer = nullptr;
PFNGLVERTEXATTRIBPOINTERPROC sm_glVertexAttribPointer = nullptr;
PFNGLVIEWPORTPROC sm_glViewport = nullptr;
}

namespace sketchmimic::gl {

namespace {

// Every GL function the renderer and ImGui's backend use: where its pointer
// goes, and whether the editor cannot run without it.
struct Entry {
  const char* name;
  void** slot;
  bool required;
};

}  // namespace

const char* LoadFunctions(ProcLoader loader) {
  static const Entry kEntries[] = {
      {"glActiveTexture", reinterpret_cast<void**>(&sm_glActiveTexture), true},
      {"glAttachShader", reinterpret_cast<void**>(&sm_glAttachShader), true},
      {"glBindBuffer", reinterpret_cast<void**>(&sm_glBindBuffer), true},
      {"glBindFramebuffer", reinterpret_cast<void**>(&sm_glBindFramebuffer), true},
      {"glBindRenderbuffer", reinterpret_cast<void**>(&sm_glBindRenderbuffer), true},
      {"glBindSampler", reinterpret_cast<void**>(&sm_glBindSampler), false},
      {"glBindTexture", reinterpret_cast<void**>(&sm_glBindTexture), true},
      {"glBindVertexArray", reinterpret_cast<void**>(&sm_glBindVertexArray), true},
      {"glBlendEquation", reinterpret_cast<void**>(&sm_glBlendEquation), true},
      {"glBlendEquationSeparate", reinterpret_cast<void**>(&sm_glBlendEquationSeparate), true},
      {"glBlendFunc", reinterpret_cast<void**>(&sm_glBlendFunc), true},
      {"glBlendFuncSeparate", reinterpret_cast<void**>(&sm_glBlendFuncSeparate), true},
      {"glBlitFramebuffer", reinterpret_cast<void**>(&sm_glBlitFramebuffer), true},
      {"glBufferData", reinterpret_cast<void**>(&sm_glBufferData), true},
      {"glBufferSubData", reinterpret_cast<void**>(&sm_glBufferSubData), true},
      {"glCheckFramebufferStatus", reinterpret_cast<void**>(&sm_glCheckFramebufferStatus), true},
      {"glClear", reinterpret_cast<void**>(&sm_glClear), true},
      {"glClearColor", reinterpret_cast<void**>(&sm_glClearColor), true},
      {"glClipControl", reinterpret_cast<void**>(&sm_glClipControl), false},
      {"glCompileShader", reinterpret_cast<void**>(&sm_glCompileShader), true},
      {"glCreateProgram", reinterpret_cast<void**>(&sm_glCreateProgram), true},
      {"glCreateShader", reinterpret_cast<void**>(&sm_glCreateShader), true},
      {"glCullFace", reinterpret_cast<void**>(&sm_glCullFace), true},
      {"glDeleteBuffers", reinterpret_cast<void**>(&sm_glDeleteBuffers), true},
      {"glDeleteFramebuffers", reinterpret_cast<void**>(&sm_glDeleteFramebuffers), true},
      {"glDeleteProgram", reinterpret_cast<void**>(&sm_glDeleteProgram), true},
      {"glDeleteRenderbuffers", reinterpret_cast<void**>(&sm_glDeleteRenderbuffers), true},
      {"glDeleteShader", reinterpret_cast<void**>(&sm_glDeleteShader), true},
      {"glDeleteTextures", reinterpret_cast<void**>(&sm_glDeleteTextures), true},
      {"glDeleteVertexArrays", reinterpret_cast<void**>(&sm_glDeleteVertexArrays), true},
      {"glDepthFunc", reinterpret_cast<void**>(&sm_glDepthFunc), true},
      {"glDepthMask", reinterpret_cast<void**>(&sm_glDepthMask), true},
      {"glDetachShader", reinterpret_cast<void**>(&sm_glDetachShader), true},
      {"glDisable", reinterpret_cast<void**>(&sm_glDisable), true},
      {"glDisableVertexAttribArray", reinterpret_cast<void**>(&sm_glDisableVertexAttribArray), true},
      {"glDrawArrays", reinterpret_cast<void**>(&sm_glDrawArrays), true},
      {"glDrawElements", reinterpret_cast<void**>(&sm_glDrawElements), true},
      {"glDrawElementsBaseVertex", reinterpret_cast<void**>(&sm_glDrawElementsBaseVertex), false},
      {"glEnable", reinterpret_cast<void**>(&sm_glEnable), true},
      {"glEnableVertexAttribArray", reinterpret_cast<void**>(&sm_glEnableVertexAttribArray), true},
      {"glFinish", reinterpret_cast<void**>(&sm_glFinish), true},
      {"glFlush", reinterpret_cast<void**>(&sm_glFlush), true},
      {"glFramebufferRenderbuffer", reinterpret_cast<void**>(&sm_glFramebufferRenderbuffer), true},
      {"glGenBuffers", reinterpret_cast<void**>(&sm_glGenBuffers), true},
      {"glGenFramebuffers", reinterpret_cast<void**>(&sm_glGenFramebuffers), true},
      {"glGenRenderbuffers", reinterpret_cast<void**>(&sm_glGenRenderbuffers), true},
      {"glGenTextures", reinterpret_cast<void**>(&sm_glGenTextures), true},
      {"glGenVertexArrays", reinterpret_cast<void**>(&sm_glGenVertexArrays), true},
      {"glGetAttribLocation", reinterpret_cast<void**>(&sm_glGetAttribLocation), true},
      {"glGetError", reinterpret_cast<void**>(&sm_glGetError), true},
      {"glGetIntegerv", reinterpret_cast<void**>(&sm_glGetIntegerv), true},
      {"glGetProgramInfoLog", reinterpret_cast<void**>(&sm_glGetProgramInfoLog), true},
      {"glGetProgramiv", reinterpret_cast<void**>(&sm_glGetProgramiv), true},
      {"glGetShaderInfoLog", reinterpret_cast<void**>(&sm_glGetShaderInfoLog), true},
      {"glGetShaderiv", reinterpret_cast<void**>(&sm_glGetShaderiv), true},
      {"glGetString", reinterpret_cast<void**>(&sm_glGetString), true},
      {"glGetStringi", reinterpret_cast<void**>(&sm_glGetStringi), false},
      {"glGetUniformLocation", reinterpret_cast<void**>(&sm_glGetUniformLocation), true},
      {"glIsEnabled", reinterpret_cast<void**>(&sm_glIsEnabled), true},
      {"glLineWidth", reinterpret_cast<void**>(&sm_glLineWidth), true},
      {"glLinkProgram", reinterpret_cast<void**>(&sm_glLinkProgram), true},
      {"glPixelStorei", reinterpret_cast<void**>(&sm_glPixelStorei), true},
      {"glPolygonMode", reinterpret_cast<void**>(&sm_glPolygonMode), false},
      {"glPolygonOffset", reinterpret_cast<void**>(&sm_glPolygonOffset), true},
      {"glReadBuffer", reinterpret_cast<void**>(&sm_glReadBuffer), true},
      {"glReadPixels", reinterpret_cast<void**>(&sm_glReadPixels), true},
      {"glRenderbufferStorage", reinterpret_cast<void**>(&sm_glRenderbufferStorage), true},
      {"glScissor", reinterpret_cast<void**>(&sm_glScissor), true},
      {"glShaderSource", reinterpret_cast<void**>(&sm_glShaderSource), true},
      {"glTexImage2D", reinterpret_cast<void**>(&sm_glTexImage2D), true},
      {"glTexParameteri", reinterpret_cast<void**>(&sm_glTexParameteri), true},
      {"glUniform1f", reinterpret_cast<void**>(&sm_glUniform1f), true},
      {"glUniform1i", reinterpret_cast<void**>(&sm_glUniform1i), true},
      {"glUniform2f", reinterpret_cast<void**>(&sm_glUniform2f), true},
      {"glUniform3f", reinterpret_cast<void**>(&sm_glUniform3f), true},
      {"glUniform3fv", reinterpret_cast<void**>(&sm_glUniform3fv), true},
      {"glUniform4f", reinterpret_cast<void**>(&sm_glUniform4f), true},
      {"glUniform4fv", reinterpret_cast<void**>(&sm_glUniform4fv), true},
      {"glUniformMatrix4fv", reinterpret_cast<void**>(&sm_glUniformMatrix4fv), true},
      {"glUseProgram", reinterpret_cast<void**>(&sm_glUseProgram), true},
      {"glVertexAttribIPointer", reinterpret_cast<void**>(&sm_glVertexAttribIPointer), true},
      {"glVertexAttribPointer", reinterpret_cast<void**>(&sm_glVertexAttribPointer), true},
      {"glViewport", reinterpret_cast<void**>(&sm_glViewport), true},
  };
  for (const Entry& e : kEntries) {
    *e.slot = loader(e.name);
    if (e.required && !*e.slot) return e.name;
  }
  return nullptr;
}

}  // namespace sketchmimic::gl
