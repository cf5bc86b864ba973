// sphere.vert — the sphere impostor's hull: an octagon around the sphere's silhouette (or the
// whole viewport's 4 corners when the eye is close to or inside the sphere), corners in clip
// space computed by the renderer (src/raster/sphere_impostor.cpp), drawn as a triangle fan.
uniform vec4 uHullCorners[8];  // SphereImpostor::kMaxHullCorners

void main() { gl_Position = uHullCorners[gl_VertexID]; }
