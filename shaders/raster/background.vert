// background.vert — the part of the viewport the background is shaded over: triangles in clip
// space computed by the renderer (raster::backgroundCover, src/raster/sphere_impostor.cpp), the
// viewport less the pixels the sphere impostor covers whole, or one triangle over all of it.
// The fragment stage works from gl_FragCoord, so the shape changes nothing but which pixels run.
const int kMaxVertices = 96;  // BackgroundCover::kMaxVertices
uniform vec2 uCover[kMaxVertices];

void main() { gl_Position = vec4(uCover[gl_VertexID], 0.0f, 1.0f); }
