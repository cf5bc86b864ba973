// sphere.vert — the sphere impostor's hull: a quadrilateral around the sphere's silhouette (or
// the whole viewport when the eye is close to or inside the sphere), four corners in clip space
// computed by the renderer (src/raster/sphere_impostor.cpp), drawn as a triangle strip.
uniform vec4 uHullCorners[4];

void main() { gl_Position = uHullCorners[gl_VertexID]; }
