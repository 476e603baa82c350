#pragma once
// The engine's OpenGL 3.3 core loader.
//
// Every GL function the engine calls is listed once in ENGINE_GL_FUNCTIONS below and resolved at
// context creation through the active backend's own GetProcAddress (GLFW, EGL or OSMesa). The
// engine never links libGL or uses libepoxy/GLEW, which dispatch through libGL and return nothing
// under an OSMesa context. Code keeps the usual names: `glDrawArrays` is a macro for the
// engine-owned pointer `engine_glDrawArrays`.

#include <string>

#include <GL/glcorearb.h>

namespace engine {

using GlProcLoader = void* (*)(const char* name);

// Resolves every listed function. Throws std::runtime_error naming the missing required entry
// points. Optional ones (KHR_debug) may stay null; check GlHasDebugOutput().
void LoadGlFunctions(GlProcLoader loader);
bool GlHasDebugOutput();

// Checks glGetError() and returns a readable description of every pending error, or "".
std::string GlErrorString();

}  // namespace engine

// X(UPPER, Name): PFNGL<UPPER>PROC gl<Name>.
#define ENGINE_GL_FUNCTIONS(X)                                        \
  X(ACTIVETEXTURE, ActiveTexture)                                     \
  X(ATTACHSHADER, AttachShader)                                       \
  X(BEGINQUERY, BeginQuery)                                           \
  X(BINDATTRIBLOCATION, BindAttribLocation)                           \
  X(BINDBUFFER, BindBuffer)                                           \
  X(BINDBUFFERBASE, BindBufferBase)                                   \
  X(BINDFRAGDATALOCATION, BindFragDataLocation)                       \
  X(BINDFRAMEBUFFER, BindFramebuffer)                                 \
  X(BINDRENDERBUFFER, BindRenderbuffer)                               \
  X(BINDTEXTURE, BindTexture)                                         \
  X(BINDVERTEXARRAY, BindVertexArray)                                 \
  X(BLENDFUNC, BlendFunc)                                             \
  X(BLITFRAMEBUFFER, BlitFramebuffer)                                 \
  X(BUFFERDATA, BufferData)                                           \
  X(BUFFERSUBDATA, BufferSubData)                                     \
  X(CHECKFRAMEBUFFERSTATUS, CheckFramebufferStatus)                   \
  X(CLEAR, Clear)                                                     \
  X(CLEARCOLOR, ClearColor)                                           \
  X(CLIENTWAITSYNC, ClientWaitSync)                                   \
  X(CLEARDEPTH, ClearDepth)                                           \
  X(COLORMASK, ColorMask)                                             \
  X(COMPILESHADER, CompileShader)                                     \
  X(CREATEPROGRAM, CreateProgram)                                     \
  X(CREATESHADER, CreateShader)                                       \
  X(CULLFACE, CullFace)                                               \
  X(DELETEBUFFERS, DeleteBuffers)                                     \
  X(DELETEFRAMEBUFFERS, DeleteFramebuffers)                           \
  X(DELETEPROGRAM, DeleteProgram)                                     \
  X(DELETEQUERIES, DeleteQueries)                                     \
  X(DELETERENDERBUFFERS, DeleteRenderbuffers)                         \
  X(DELETESHADER, DeleteShader)                                       \
  X(DELETESYNC, DeleteSync)                                           \
  X(DELETETEXTURES, DeleteTextures)                                   \
  X(DELETEVERTEXARRAYS, DeleteVertexArrays)                           \
  X(DEPTHFUNC, DepthFunc)                                             \
  X(DEPTHMASK, DepthMask)                                             \
  X(DISABLE, Disable)                                                 \
  X(DRAWARRAYS, DrawArrays)                                           \
  X(DRAWARRAYSINSTANCED, DrawArraysInstanced)                         \
  X(DRAWBUFFER, DrawBuffer)                                           \
  X(DRAWELEMENTS, DrawElements)                                       \
  X(DRAWELEMENTSBASEVERTEX, DrawElementsBaseVertex)                   \
  X(DRAWELEMENTSINSTANCED, DrawElementsInstanced)                     \
  X(DRAWELEMENTSINSTANCEDBASEVERTEX, DrawElementsInstancedBaseVertex) \
  X(ENABLE, Enable)                                                   \
  X(ENABLEVERTEXATTRIBARRAY, EnableVertexAttribArray)                 \
  X(ENDQUERY, EndQuery)                                               \
  X(FENCESYNC, FenceSync)                                             \
  X(FINISH, Finish)                                                   \
  X(FLUSH, Flush)                                                     \
  X(FRAMEBUFFERRENDERBUFFER, FramebufferRenderbuffer)                 \
  X(FRAMEBUFFERTEXTURE2D, FramebufferTexture2D)                       \
  X(FRONTFACE, FrontFace)                                             \
  X(GENBUFFERS, GenBuffers)                                           \
  X(GENERATEMIPMAP, GenerateMipmap)                                   \
  X(GENFRAMEBUFFERS, GenFramebuffers)                                 \
  X(GENQUERIES, GenQueries)                                           \
  X(GENRENDERBUFFERS, GenRenderbuffers)                               \
  X(GENTEXTURES, GenTextures)                                         \
  X(GENVERTEXARRAYS, GenVertexArrays)                                 \
  X(GETERROR, GetError)                                               \
  X(GETINTEGERV, GetIntegerv)                                         \
  X(GETPROGRAMINFOLOG, GetProgramInfoLog)                             \
  X(GETPROGRAMIV, GetProgramiv)                                       \
  X(GETQUERYOBJECTUI64V, GetQueryObjectui64v)                         \
  X(GETSHADERINFOLOG, GetShaderInfoLog)                               \
  X(GETSHADERIV, GetShaderiv)                                         \
  X(GETSTRING, GetString)                                             \
  X(GETSTRINGI, GetStringi)                                           \
  X(GETUNIFORMBLOCKINDEX, GetUniformBlockIndex)                       \
  X(GETUNIFORMLOCATION, GetUniformLocation)                           \
  X(LINEWIDTH, LineWidth)                                             \
  X(LINKPROGRAM, LinkProgram)                                         \
  X(PIXELSTOREI, PixelStorei)                                         \
  X(POLYGONMODE, PolygonMode)                                         \
  X(POLYGONOFFSET, PolygonOffset)                                     \
  X(QUERYCOUNTER, QueryCounter)                                       \
  X(READBUFFER, ReadBuffer)                                           \
  X(READPIXELS, ReadPixels)                                           \
  X(RENDERBUFFERSTORAGE, RenderbufferStorage)                         \
  X(RENDERBUFFERSTORAGEMULTISAMPLE, RenderbufferStorageMultisample)   \
  X(SCISSOR, Scissor)                                                 \
  X(SHADERSOURCE, ShaderSource)                                       \
  X(TEXBUFFER, TexBuffer)                                             \
  X(TEXIMAGE2D, TexImage2D)                                           \
  X(TEXPARAMETERI, TexParameteri)                                     \
  X(TEXSUBIMAGE2D, TexSubImage2D)                                     \
  X(UNIFORM1F, Uniform1f)                                             \
  X(UNIFORM1I, Uniform1i)                                             \
  X(UNIFORM2FV, Uniform2fv)                                           \
  X(UNIFORM3FV, Uniform3fv)                                           \
  X(UNIFORM4FV, Uniform4fv)                                           \
  X(UNIFORMBLOCKBINDING, UniformBlockBinding)                         \
  X(UNIFORMMATRIX3FV, UniformMatrix3fv)                               \
  X(UNIFORMMATRIX4FV, UniformMatrix4fv)                               \
  X(USEPROGRAM, UseProgram)                                           \
  X(VERTEXATTRIBDIVISOR, VertexAttribDivisor)                         \
  X(VERTEXATTRIBIPOINTER, VertexAttribIPointer)                       \
  X(VERTEXATTRIBPOINTER, VertexAttribPointer)                         \
  X(VIEWPORT, Viewport)

// KHR_debug (core in 4.3): used when present, never required.
#define ENGINE_GL_OPTIONAL_FUNCTIONS(X)         \
  X(DEBUGMESSAGECALLBACK, DebugMessageCallback) \
  X(DEBUGMESSAGECONTROL, DebugMessageControl)

#define ENGINE_GL_DECLARE(UPPER, Name) extern PFNGL##UPPER##PROC engine_gl##Name;
ENGINE_GL_FUNCTIONS(ENGINE_GL_DECLARE)
ENGINE_GL_OPTIONAL_FUNCTIONS(ENGINE_GL_DECLARE)
#undef ENGINE_GL_DECLARE

#include "engine/graphics/gl_names.h"
