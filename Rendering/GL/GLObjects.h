/**
 * @file GL/GLObjects.h
 * @brief The raw OpenGL objects the scattering passes need and VTK 9.1 does not wrap: compute
 * programs, 2D array textures and shader storage buffers (compute helpers came with VTK 9.4,
 * docs/environment.md). Internal to the passes; each object lives in one context and must be
 * released with that context current (the passes do it in ReleaseGraphicsResources).
 */
#ifndef pssGLObjects_h
#define pssGLObjects_h

#include <functional>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkOpenGLState;

namespace pss
{
namespace gl
{

/**
 * What this context can do, as the passes see it (current context). Two environment
 * variables lower it, so that tests and users can see a smaller GL's behaviour on any
 * machine: PSS_SIMULATE_GL_VERSION=MAJOR.MINOR (for example 4.1: no compute shaders) and
 * PSS_SIMULATE_MAX_TEXTURE_SIZE=N. Values that would raise the real limits are ignored.
 */
struct Capabilities
{
  int Major = 0;          ///< OpenGL version
  int Minor = 0;
  int MaxTextureSize = 0; ///< GL_MAX_TEXTURE_SIZE
  bool SimulatedVersion = false;     ///< PSS_SIMULATE_GL_VERSION lowered the version
  bool SimulatedTextureSize = false; ///< PSS_SIMULATE_MAX_TEXTURE_SIZE lowered the size

  /// Compute shaders, image load/store and storage buffers: core since OpenGL 4.3.
  bool HasComputeShaders() const { return this->Major > 4 || (this->Major == 4 && this->Minor >= 3); }
  /// "4.5", or "4.1 (PSS_SIMULATE_GL_VERSION)".
  std::string VersionString() const;
};
Capabilities QueryCapabilities();

/// A linked compute program (glCreateShader(GL_COMPUTE_SHADER)).
class ComputeProgram
{
public:
  ComputeProgram() = default;
  ComputeProgram(const ComputeProgram&) = delete;
  ComputeProgram& operator=(const ComputeProgram&) = delete;
  ~ComputeProgram() = default; // Release() must run with the context current

  /// Compiles and links @p source; on failure returns false with the driver's log in @p log.
  bool Build(const std::string& source, std::string& log);
  /// Built from @p source: kept if it already is, built (again) otherwise.
  bool Ready(const std::string& source, std::string& log)
  {
    return (this->IsBuilt() && this->BuiltSource == source) || this->Build(source, log);
  }
  bool IsBuilt() const { return this->Handle != 0; }
  /// The source it was built from (to rebuild only when it changes).
  const std::string& Source() const { return this->BuiltSource; }
  /// Makes it current; VTK's shader cache is told first, so that its next bind is not skipped.
  void Use(vtkOpenGLRenderWindow* window);
  void SetInt(const char* name, int value);
  void SetInts(const char* name, int count, const int* values);
  void SetIVec2(const char* name, const int value[2]);
  void SetFloat(const char* name, float value);
  void SetVec3(const char* name, const float value[3]);
  void SetMat4(const char* name, const float columnMajor[16]);
  void SetMat4s(const char* name, int count, const float* columnMajor);
  /// Reads its uniform block @p name from the uniform buffer bound at @p binding.
  void BindUniformBlock(const char* name, unsigned int binding);
  /// glDispatchCompute over @p invocations threads in x (rounded up to the local size).
  void Dispatch1D(int invocations, int localSize);
  void Dispatch2D(int width, int height, int localSize);
  void Release();
  /// Forgets the object without GL calls: its context is gone, and the object with it.
  void Abandon() { this->Handle = 0; this->BuiltSource.clear(); }

private:
  unsigned int Handle = 0;
  std::string BuiltSource;
};

/// GL internal format of the filtered-basis storage for 8, 16 or 32 bit per value, and the
/// matching image format qualifier of imageStore (docs/environment.md: they must agree).
/// Normalised sums lie in [-1, 1]: 8 and 16 bit are signed normalised, 32 bit is float.
unsigned int FilteredBasisInternalFormat(int bits);
const char* FilteredBasisImageFormat(int bits);

/// A 2D array texture of RGBA texels (glTexStorage3D), linearly filtered, clamped to its edge.
class ArrayTexture
{
public:
  ArrayTexture() = default;
  ArrayTexture(const ArrayTexture&) = delete;
  ArrayTexture& operator=(const ArrayTexture&) = delete;

  /// (Re)allocates when size or format changed; returns false with GL's error if it failed.
  bool Allocate(int width, int height, int layers, unsigned int internalFormat, std::string& error);
  int Width() const { return this->Size[0]; }
  int Height() const { return this->Size[1]; }
  int Layers() const { return this->Size[2]; }
  unsigned int InternalFormat() const { return this->Format; }
  /// Bytes of texture memory (4 values per texel per layer).
  long long Bytes() const;
  /// Binds every layer to image unit @p unit for imageStore (layered = GL_TRUE).
  void BindImage(unsigned int unit, unsigned int access) const;
  /// Binds it for sampling on texture unit @p unit (through VTK's state cache).
  void BindSampler(vtkOpenGLState* state, int unit) const;
  /// Reads layer-major RGBA floats: [layer][row][column][4].
  void Read(std::vector<float>& out) const;
  void Release();
  /// Forgets the texture without GL calls (its context is gone).
  void Abandon()
  {
    this->Handle = this->Format = 0;
    this->Size[0] = this->Size[1] = this->Size[2] = 0;
  }

private:
  unsigned int Handle = 0;
  unsigned int Format = 0;
  int Size[3] = { 0, 0, 0 };
};

/// A shader storage buffer of floats.
class StorageBuffer
{
public:
  StorageBuffer() = default;
  StorageBuffer(const StorageBuffer&) = delete;
  StorageBuffer& operator=(const StorageBuffer&) = delete;
  void Upload(const std::vector<float>& values);
  /// Reads the first values.size() floats back (after a GL_BUFFER_UPDATE_BARRIER_BIT).
  void Read(std::vector<float>& values) const;
  void Bind(unsigned int binding) const;
  void Release();
  /// Forgets the buffer without GL calls (its context is gone).
  void Abandon() { this->Handle = 0; this->Capacity = 0; }

private:
  unsigned int Handle = 0;
  size_t Capacity = 0;
};

/**
 * A uniform buffer (std140 data a program's uniform block reads) for the length of a scope:
 * made with @p bytes of @p data and bound at @p binding; unbound and deleted at its end, so
 * that it never outlives the draws that read it (nor needs releasing with its context).
 */
class ScopedUniformBuffer
{
public:
  ScopedUniformBuffer(const void* data, size_t bytes, unsigned int binding);
  ~ScopedUniformBuffer();
  ScopedUniformBuffer(const ScopedUniformBuffer&) = delete;
  ScopedUniformBuffer& operator=(const ScopedUniformBuffer&) = delete;

private:
  unsigned int Handle = 0;
  unsigned int Binding;
};

/// Points @p program's uniform block @p name (if it has it) at the buffer bound at @p binding.
void BindUniformBlock(unsigned int program, const char* name, unsigned int binding);

/// Human-readable name of a GL error code ("GL_OUT_OF_MEMORY"), for error messages.
std::string ErrorName(unsigned int error);

/// The wall-clock seconds @p work takes to finish on the GL (glFinish before and after): a
/// plan's measure, once per plan, never per frame.
double FinishedSeconds(const std::function<void()>& work);

} // namespace gl
} // namespace pss

#endif
