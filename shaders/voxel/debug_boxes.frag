// Debug view colour (linear; the tone-map pass only encodes it to sRGB).
layout(location = 0) in vec3 vColor;
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(vColor, 1.0); }
