// cube_face.glsl — the direction through texel coordinates (s, t) in [0,1]^2 of cube face
// `face` (0..5 = +X, -X, +Y, -Y, +Z, -Z), the inverse of the OpenGL 4.5 spec's table 8.19
// (sec. 8.13, "Cube Map Texture Selection"): with (a, b) = 2 (s, t) - 1,
// +X: (1, -b, -a)  -X: (-1, -b, a)  +Y: (a, 1, b)  -Y: (a, -1, -b)  +Z: (a, -b, 1)  -Z: (-a, -b, -1).
// GPU-only (the CPU never addresses cube maps).
#ifndef PBR_IBL_CUBE_FACE_GLSL
#define PBR_IBL_CUBE_FACE_GLSL

// The unnormalized direction (on the plane at distance 1) through face coordinates
// (a, b) = 2 (s, t) - 1: linear in (a, b), so a sum can step along a row by adding.
vec3 cubeFacePoint(int face, vec2 ab) {
    float a = ab.x;
    float b = ab.y;
    vec3 d;
    if (face == 0)
        d = vec3(1.0f, -b, -a);
    else if (face == 1)
        d = vec3(-1.0f, -b, a);
    else if (face == 2)
        d = vec3(a, 1.0f, b);
    else if (face == 3)
        d = vec3(a, -1.0f, -b);
    else if (face == 4)
        d = vec3(a, -b, 1.0f);
    else
        d = vec3(-a, -b, -1.0f);
    return d;
}

vec3 cubeFaceDirection(int face, vec2 st) {
    return normalize(cubeFacePoint(face, 2.0f * st - 1.0f));
}

// Solid angle of one texel of a cube face of size n, at the face centre: the pixel footprint
// Omega_p of filtered importance sampling (Krivanek & Colbert 2008, eq. 13, 4 pi / (6 n^2)).
float cubeTexelSolidAngle(float n) { return 4.0f * PI / (6.0f * n * n); }

// Solid angle of texel (i, j) of a face of size n: the integral of dA / (1 + a^2 + b^2)^(3/2)
// over the texel on the plane at distance 1, in closed form through the corner function
// atan(ab / sqrt(1 + a^2 + b^2)) (Driscoll, "Cubemap texel solid angle", 2012).
float cornerArea(float a, float b) { return atan(a * b, sqrt(1.0f + a * a + b * b)); }
float texelSolidAngle(int i, int j, int n) {
    float x0 = 2.0f * float(i) / float(n) - 1.0f;
    float y0 = 2.0f * float(j) / float(n) - 1.0f;
    float x1 = 2.0f * float(i + 1) / float(n) - 1.0f;
    float y1 = 2.0f * float(j + 1) / float(n) - 1.0f;
    return cornerArea(x0, y0) - cornerArea(x0, y1) - cornerArea(x1, y0) + cornerArea(x1, y1);
}

#endif  // PBR_IBL_CUBE_FACE_GLSL
