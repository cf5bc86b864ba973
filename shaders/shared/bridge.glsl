// bridge.glsl — the one file that lets shaders/shared/ compile as GLSL and as C++ with GLM.
//
// Rules for every other file in shaders/shared/ (see ../shared/guide/STYLE.md):
// - Include this file first (the GLSL loader and src/core/shading.h do); never test __cplusplus
//   anywhere else.
// - Plain structs filled field by field, plain functions marked FN, arguments by value, results by
//   return value (no out/inout: GLSL copies, C++ would alias).
// - Float literals carry the f suffix, no swizzles (use .x .y .z), no default arguments,
//   templates, enums or member functions, and no names reserved by either language (sample,
//   input, output, filter, common, and, or, not, ...).
// - Include guards with #ifndef, which both preprocessors understand.
#ifndef PBR_SHARED_BRIDGE_GLSL
#define PBR_SHARED_BRIDGE_GLSL

#ifdef __cplusplus
// C++: src/core/shading.h includes this at global scope, then the other shared files inside
// namespace pbr::shading with `using namespace glm`.
#include <glm/glm.hpp>
#include <glm/integer.hpp>
#define FN inline
#else
#define FN
#endif

#endif  // PBR_SHARED_BRIDGE_GLSL
