// window_ray.glsl — the camera ray through a GL window position (pixel centres at +0.5, row 0 at
// the bottom): normalize(uRayBase + x uRayDx + y uRayDy), raster::windowRays
// (src/raster/sphere_impostor.h), the camera's primaryRayDirection with the film's rows counted
// from the bottom. Affine in the window position: three multiply-adds per fragment.
uniform vec3 uRayBase;
uniform vec3 uRayDx;
uniform vec3 uRayDy;

vec3 cameraRay(vec2 window) { return normalize(uRayBase + window.x * uRayDx + window.y * uRayDy); }
