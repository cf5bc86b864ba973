// fullscreen.vert — one triangle that covers the viewport (no vertex buffer: gl_VertexID 0..2).
// The fragment stages work from gl_FragCoord, whose centres sit at texel centres (x + 0.5).
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(2.0f * p - 1.0f, 0.0f, 1.0f);
}
