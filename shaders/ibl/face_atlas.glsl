// face_atlas.glsl — which cube face texel a fragment of the face atlas stands for. The baker
// draws all six faces of a small level in ONE draw into a 2D atlas and copies each face out
// (environment_maps.cpp): llvmpipe bins a draw into 64x64-pixel tiles and hands whole tiles to
// its threads, so a face of <= 64^2 drawn alone is one tile on one thread. Face f's n x n texels
// sit at uFaceOrigin[f] (the baker's layout puts three faces in each of two tiles, or one face
// per tile from 64^2 up); a fragment outside every face has face -1.
#ifndef PBR_IBL_FACE_ATLAS_GLSL
#define PBR_IBL_FACE_ATLAS_GLSL

uniform ivec2 uFaceOrigin[6];

struct AtlasTexel {
    int face;
    ivec2 texel;  // (i, j) within the face, as gl_FragCoord.xy - 0.5 of a draw into the face
};

AtlasTexel atlasTexel(ivec2 fragment, int n) {
    AtlasTexel result;
    result.face = -1;
    result.texel = ivec2(0);
    for (int face = 0; face < 6; ++face) {
        ivec2 local = fragment - uFaceOrigin[face];
        if (all(greaterThanEqual(local, ivec2(0))) && all(lessThan(local, ivec2(n)))) {
            result.face = face;
            result.texel = local;
        }
    }
    return result;
}

// The texel-centre coordinates in [0,1]^2 that a draw into the face itself gets from
// gl_FragCoord.xy / n: i + 0.5 is exact in float, so the quotient is bit for bit the same.
vec2 atlasFaceCoords(AtlasTexel t, float n) { return (vec2(t.texel) + 0.5f) / n; }

#endif  // PBR_IBL_FACE_ATLAS_GLSL
