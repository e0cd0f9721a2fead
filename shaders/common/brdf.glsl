// Lambert + GGX (Trowbridge-Reitz, height-correlated Smith, Schlick Fresnel), the glTF metallic-roughness model.

float ggxD(float nh, float a2) {
    float d = nh * nh * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

float smithVisibility(float nv, float nl, float a2) {
    float gv = nl * sqrt(nv * nv * (1.0 - a2) + a2);
    float gl = nv * sqrt(nl * nl * (1.0 - a2) + a2);
    return 0.5 / max(gv + gl, 1e-6);
}

vec3 fresnelSchlick(vec3 f0, float vh) { return f0 + (1.0 - f0) * pow(1.0 - vh, 5.0); }

// The share of light mirrored towards the viewer by a surface (metallic-roughness F0, Schlick at n.v): what the
// cone-traced indirect specular radiance is weighted by.
vec3 specularReflectance(vec3 baseColor, float metallic, vec3 n, vec3 v) {
    return fresnelSchlick(mix(vec3(0.04), baseColor, metallic), max(dot(n, v), 0.0));
}

// Outgoing radiance per unit irradiance from direction l (already multiplied by cos on the caller's side).
vec3 brdf(vec3 n, vec3 v, vec3 l, vec3 baseColor, float roughness, float metallic) {
    vec3 h = normalize(v + l);
    float nv = max(dot(n, v), 1e-4), nl = max(dot(n, l), 0.0), nh = max(dot(n, h), 0.0), vh = max(dot(v, h), 0.0);
    float a = max(roughness * roughness, 0.002);
    float a2 = a * a;
    vec3 f0 = mix(vec3(0.04), baseColor, metallic);
    vec3 f = fresnelSchlick(f0, vh);
    vec3 spec = f * ggxD(nh, a2) * smithVisibility(nv, nl, a2);
    vec3 diffuse = (1.0 - f) * (1.0 - metallic) * baseColor / PI;
    return diffuse + spec;
}
