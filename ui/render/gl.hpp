// OpenGL function pointers, loaded at run time from whichever context is
// current (GLFW window or OSMesa), so one binary renders in both.
// Generated list: every GL function the editor and the ImGui OpenGL3 backend use.
// The ImGui backend is compiled with this header force-included.
#pragma once

#include <GL/glcorearb.h>

#ifdef __cplusplus
extern "C" {
#endif
extern PFNGLACTIVETEXTUREPROC sm_glActiveTexture;
extern PFNGLATTACHSHADERPROC sm_glAttachShader;
extern PFNGLBINDBUFFERPROC sm_glBindBuffer;
extern PFNGLBINDFRAMEBUFFERPROC sm_glBindFramebuffer;
extern PFNGLBINDRENDERBUFFERPROC sm_glBindRenderbuffer;
extern PFNGLBINDSAMPLERPROC sm_glBindSampler;
extern PFNGLBINDTEXTUREPROC sm_glBindTexture;
extern PFNGLBINDVERTEXARRAYPROC sm_glBindVertexArray;
extern PFNGLBLENDEQUATIONPROC sm_glBlendEquation;
extern PFNGLBLENDEQUATIONSEPARATEPROC sm_glBlendEquationSeparate;
extern PFNGLBLENDFUNCPROC sm_glBlendFunc;
extern PFNGLBLENDFUNCSEPARATEPROC sm_glBlendFuncSeparate;
extern PFNGLBLITFRAMEBUFFERPROC sm_glBlitFramebuffer;
extern PFNGLBUFFERDATAPROC sm_glBufferData;
extern PFNGLBUFFERSUBDATAPROC sm_glBufferSubData;
extern PFNGLCHECKFRAMEBUFFERSTATUSPROC sm_glCheckFramebufferStatus;
extern PFNGLCLEARPROC sm_glClear;
extern PFNGLCLEARCOLORPROC sm_glClearColor;
extern PFNGLCLIPCONTROLPROC sm_glClipControl;
extern PFNGLCOMPILESHADERPROC sm_glCompileShader;
extern PFNGLCREATEPROGRAMPROC sm_glCreateProgram;
extern PFNGLCREATESHADERPROC sm_glCreateShader;
extern PFNGLCULLFACEPROC sm_glCullFace;
extern PFNGLDELETEBUFFERSPROC sm_glDeleteBuffers;
extern PFNGLDELETEFRAMEBUFFERSPROC sm_glDeleteFramebuffers;
extern PFNGLDELETEPROGRAMPROC sm_glDeleteProgram;
extern PFNGLDELETERENDERBUFFERSPROC sm_glDeleteRenderbuffers;
extern PFNGLDELETESHADERPROC sm_glDeleteShader;
extern PFNGLDELETETEXTURESPROC sm_glDeleteTextures;
extern PFNGLDELETEVERTEXARRAYSPROC sm_glDeleteVertexArrays;
extern PFNGLDEPTHFUNCPROC sm_glDepthFunc;
extern PFNGLDEPTHMASKPROC sm_glDepthMask;
extern PFNGLDETACHSHADERPROC sm_glDetachShader;
extern PFNGLDISABLEPROC sm_glDisable;
extern PFNGLDISABLEVERTEXATTRIBARRAYPROC sm_glDisableVertexAttribArray;
extern PFNGLDRAWARRAYSPROC sm_glDrawArrays;
extern PFNGLDRAWELEMENTSPROC sm_glDrawElements;
extern PFNGLDRAWELEMENTSBASEVERTEXPROC sm_glDrawElementsBaseVertex;
extern PFNGLENABLEPROC sm_glEnable;
extern PFNGLENABLEVERTEXATTRIBARRAYPROC sm_glEnableVertexAttribArray;
extern PFNGLFINISHPROC sm_glFinish;
extern PFNGLFLUSHPROC sm_glFlush;
extern PFNGLFRAMEBUFFERRENDERBUFFERPROC sm_glFramebufferRenderbuffer;
extern PFNGLGENBUFFERSPROC sm_glGenBuffers;
extern PFNGLGENFRAMEBUFFERSPROC sm_glGenFramebuffers;
extern PFNGLGENRENDERBUFFERSPROC sm_glGenRenderbuffers;
extern PFNGLGENTEXTURESPROC sm_glGenTextures;
extern PFNGLGENVERTEXARRAYSPROC sm_glGenVertexArrays;
extern PFNGLGETATTRIBLOCATIONPROC sm_glGetAttribLocation;
extern PFNGLGETERRORPROC sm_glGetError;
extern PFNGLGETINTEGERVPROC sm_glGetIntegerv;
extern PFNGLGETPROGRAMINFOLOGPROC sm_glGetProgramInfoLog;
extern PFNGLGETPROGRAMIVPROC sm_glGetProgramiv;
extern PFNGLGETSHADERINFOLOGPROC sm_glGetShaderInfoLog;
extern PFNGLGETSHADERIVPROC sm_glGetShaderiv;
extern PFNGLGETSTRINGPROC sm_glGetString;
extern PFNGLGETSTRINGIPROC sm_glGetStringi;
extern PFNGLGETUNIFORMLOCATIONPROC sm_glGetUniformLocation;
extern PFNGLISENABLEDPROC sm_glIsEnabled;
extern PFNGLLINEWIDTHPROC sm_glLineWidth;
extern PFNGLLINKPROGRAMPROC sm_glLinkProgram;
extern PFNGLPIXELSTOREIPROC sm_glPixelStorei;
extern PFNGLPOLYGONMODEPROC sm_glPolygonMode;
extern PFNGLPOLYGONOFFSETPROC sm_glPolygonOffset;
extern PFNGLREADBUFFERPROC sm_glReadBuffer;
extern PFNGLREADPIXELSPROC sm_glReadPixels;
extern PFNGLRENDERBUFFERSTORAGEPROC sm_glRenderbufferStorage;
extern PFNGLSCISSORPROC sm_glScissor;
extern PFNGLSHADERSOURCEPROC sm_glShaderSource;
extern PFNGLTEXIMAGE2DPROC sm_glTexImage2D;
extern PFNGLTEXPARAMETERIPROC sm_glTexParameteri;
extern PFNGLUNIFORM1FPROC sm_glUniform1f;
extern PFNGLUNIFORM1IPROC sm_glUniform1i;
extern PFNGLUNIFORM2FPROC sm_glUniform2f;
extern PFNGLUNIFORM3FPROC sm_glUniform3f;
extern PFNGLUNIFORM3FVPROC sm_glUniform3fv;
extern PFNGLUNIFORM4FPROC sm_glUniform4f;
extern PFNGLUNIFORM4FVPROC sm_glUniform4fv;
extern PFNGLUNIFORMMATRIX4FVPROC sm_glUniformMatrix4fv;
extern PFNGLUSEPROGRAMPROC sm_glUseProgram;
extern PFNGLVERTEXATTRIBIPOINTERPROC sm_glVertexAttribIPointer;
extern PFNGLVERTEXATTRIBPOINTERPROC sm_glVertexAttribPointer;
extern PFNGLVIEWPORTPROC sm_glViewport;
#ifdef __cplusplus
}
#endif

#define glActiveTexture sm_glActiveTexture
#define glAttachShader sm_glAttachShader
#define glBindBuffer sm_glBindBuffer
#define glBindFramebuffer sm_glBindFramebuffer
#define glBindRenderbuffer sm_glBindRenderbuffer
#define glBindSampler sm_glBindSampler
#define glBindTexture sm_glBindTexture
#define glBindVertexArray sm_glBindVertexArray
#define glBlendEquation sm_glBlendEquation
#define glBlendEquationSeparate sm_glBlendEquationSeparate
#define glBlendFunc sm_glBlendFunc
#define glBlendFuncSeparate sm_glBlendFuncSeparate
#define glBlitFramebuffer sm_glBlitFramebuffer
#define glBufferData sm_glBufferData
#define glBufferSubData sm_glBufferSubData
#define glCheckFramebufferStatus sm_glCheckFramebufferStatus
#define glClear sm_glClear
#define glClearColor sm_glClearColor
#define glClipControl sm_glClipControl
#define glCompileShader sm_glCompileShader
#define glCreateProgram sm_glCreateProgram
#define glCreateShader sm_glCreateShader
#define glCullFace sm_glCullFace
#define glDeleteBuffers sm_glDeleteBuffers
#define glDeleteFramebuffers sm_glDeleteFramebuffers
#define glDeleteProgram sm_glDeleteProgram
#define glDeleteRenderbuffers sm_glDeleteRenderbuffers
#define glDeleteShader sm_glDeleteShader
#define glDeleteTextures sm_glDeleteTextures
#define glDeleteVertexArrays sm_glDeleteVertexArrays
#define glDepthFunc sm_glDepthFunc
#define glDepthMask sm_glDepthMask
#define glDetachShader sm_glDetachShader
#define glDisable sm_glDisable
#define glDisableVertexAttribArray sm_glDisableVertexAttribArray
#define glDrawArrays sm_glDrawArrays
#define glDrawElements sm_glDrawElements
#define glDrawElementsBaseVertex sm_glDrawElementsBaseVertex
#define glEnable sm_glEnable
#define glEnableVertexAttribArray sm_glEnableVertexAttribArray
#define glFinish sm_glFinish
#define glFlush sm_glFlush
#define glFramebufferRenderbuffer sm_glFramebufferRenderbuffer
#define glGenBuffers sm_glGenBuffers
#define glGenFramebuffers sm_glGenFramebuffers
#define glGenRenderbuffers sm_glGenRenderbuffers
#define glGenTextures sm_glGenTextures
#define glGenVertexArrays sm_glGenVertexArrays
#define glGetAttribLocation sm_glGetAttribLocation
#define glGetError sm_glGetError
#define glGetIntegerv sm_glGetIntegerv
#define glGetProgramInfoLog sm_glGetProgramInfoLog
#define glGetProgramiv sm_glGetProgramiv
#define glGetShaderInfoLog sm_glGetShaderInfoLog
#define glGetShaderiv sm_glGetShaderiv
#define glGetString sm_glGetString
#define glGetStringi sm_glGetStringi
#define glGetUniformLocation sm_glGetUniformLocation
#define glIsEnabled sm_glIsEnabled
#define glLineWidth sm_glLineWidth
#define glLinkProgram sm_glLinkProgram
#define glPixelStorei sm_glPixelStorei
#define glPolygonMode sm_glPolygonMode
#define glPolygonOffset sm_glPolygonOffset
#define glReadBuffer sm_glReadBuffer
#define glReadPixels sm_glReadPixels
#define glRenderbufferStorage sm_glRenderbufferStorage
#define glScissor sm_glScissor
#define glShaderSource sm_glShaderSource
#define glTexImage2D sm_glTexImage2D
#define glTexParameteri sm_glTexParameteri
#define glUniform1f sm_glUniform1f
#define glUniform1i sm_glUniform1i
#define glUniform2f sm_glUniform2f
#define glUniform3f sm_glUniform3f
#define glUniform3fv sm_glUniform3fv
#define glUniform4f sm_glUniform4f
#define glUniform4fv sm_glUniform4fv
#define glUniformMatrix4fv sm_glUniformMatrix4fv
#define glUseProgram sm_glUseProgram
#define glVertexAttribIPointer sm_glVertexAttribIPointer
#define glVertexAttribPointer sm_glVertexAttribPointer
#define glViewport sm_glViewport

#ifdef __cplusplus
namespace sketchmimic::gl {
using ProcLoader = void* (*)(const char* name);
/// Loads every function through `loader`; returns the name of the first
/// required one that is missing, or nullptr on success.
const char* LoadFunctions(ProcLoader loader);
}  // namespace sketchmimic::gl
#endif
