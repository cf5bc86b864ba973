// mesh.vert — world-space meshes (pbr::Mesh has node transforms applied) through the shared
// camera's matrices (src/core/camera.h: viewMatrix, projectionMatrix).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aTangent;  // xyz tangent, w = bitangent sign (glTF)

uniform mat4 uViewProjection;

out vec3 vPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;

void main() {
    vPosition = aPosition;
    vNormal = aNormal;
    vUv = aUv;
    vTangent = aTangent;
    gl_Position = uViewProjection * vec4(aPosition, 1.0f);
}
