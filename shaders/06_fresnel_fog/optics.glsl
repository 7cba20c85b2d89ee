// Fresnel reflectance and refraction: the GLSL twins of chapters/06_fresnel_fog/optics.cpp (same
// names, same conventions; tested against it in tests/gl/test_parity_optics.cpp).
// cosThetaI: cosine between the incoming ray and the normal on its side, clamped to [0, 1];
// n1: the index on the side the light comes from, n2: the other side. F = reflected fraction.

// ((n1 - n2) / (n1 + n2))^2: 0.0204 for air and water.
float fresnelF0(float n1, float n2) {
    float r = (n1 - n2) / (n1 + n2);
    return r * r;
}

// F0 + (1 - F0)(1 - cos)^5. Blind to total internal reflection: from below use
// schlickFresnelDirectional.
float schlickFresnel(float cosTheta, float f0) {
    float m = 1.0 - clamp(cosTheta, 0.0, 1.0);
    float m2 = m * m;
    return f0 + (1.0 - f0) * m2 * m2 * m;
}

// The unpolarised Fresnel equations; 1 under total internal reflection, 0 where n1 = n2.
float exactFresnel(float cosThetaI, float n1, float n2) {
    if (n1 == n2) {
        return 0.0;
    }
    float cosI = clamp(cosThetaI, 0.0, 1.0);
    float ratio = n1 / n2;
    float sinT2 = ratio * ratio * (1.0 - cosI * cosI);
    if (sinT2 > 1.0) {
        return 1.0;
    }
    float cosT = sqrt(1.0 - sinT2);
    float rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
    float rp = (n1 * cosT - n2 * cosI) / (n1 * cosT + n2 * cosI);
    return 0.5 * (rs * rs + rp * rp);
}

// Schlick with the cosine on the thinner side (the transmitted angle from below), and 1 under
// total internal reflection: within 0.059 of exactFresnel in both directions.
float schlickFresnelDirectional(float cosThetaI, float n1, float n2) {
    float cosTheta = clamp(cosThetaI, 0.0, 1.0);
    if (n1 > n2) {
        float ratio = n1 / n2;
        float sinT2 = ratio * ratio * (1.0 - cosTheta * cosTheta);
        if (sinT2 > 1.0) {
            return 1.0;
        }
        cosTheta = sqrt(1.0 - sinT2);
    }
    return schlickFresnel(cosTheta, fresnelF0(n1, n2));
}

// The textbook port's heuristic clamp(acos(cos) - 0.3, 0, 1)^3, shown for comparison only
// (0 at normal incidence, 1 from 74.5 degrees on).
float textbookFresnel(float cosTheta) {
    float t = clamp(acos(clamp(cosTheta, -1.0, 1.0)) - 0.3, 0.0, 1.0);
    return t * t * t;
}

// The built-in refract() under the project's name (zero vector under total internal
// reflection); eta = n1 / n2.
vec3 refractDirection(vec3 incident, vec3 normal, float eta) {
    return refract(incident, normal, eta);
}
