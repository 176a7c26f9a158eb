// The physically based sky (docs/renderer.md, "Time of day and sky"): Preetham, Shirley and Smits 1999,
// "A Practical Analytic Model for Daylight". Luminance Y and chromaticity x, y toward a direction are the
// zenith's values times the Perez function F(theta, gamma) / F(0, theta_sun), theta the direction's
// angle from the zenith and gamma its angle from the sun. The renderer computes the five Perez
// coefficients per channel and the zenith's values over F(0, theta_sun) from the sun and the turbidity
// (engine/sky_model.cpp), once per frame; this evaluates them per sky-grid vertex.
//
// frame.skyPerez[0..4]: A..E for (Y, x, y) in xyz; skyPerez[0].w = 1 when the model draws the sky.
// frame.skyZenithYxy: xyz = (Y, x, y) at the zenith over F(0, theta_sun), Y times the exposure.

bool skyModelOn()
{
    return frame.skyPerez[0].w > 0.5;
}

vec3 skyModelRadiance(vec3 dir)
{
    // Below the horizon (seen past the terrain's edge) the horizon's colour goes on.
    float cosTheta = max(dir.y, 0.03);
    float cosGamma = clamp(dot(dir, frame.sunDirection.xyz), -1.0, 1.0);
    float gamma = acos(cosGamma);
    vec3 f = (1.0 + frame.skyPerez[0].xyz * exp(frame.skyPerez[1].xyz / cosTheta)) *
             (1.0 + frame.skyPerez[2].xyz * exp(frame.skyPerez[3].xyz * gamma) + frame.skyPerez[4].xyz * cosGamma * cosGamma);
    vec3 Yxy = frame.skyZenithYxy.xyz * f;
    // xyY to XYZ to linear sRGB (Rec. 709 primaries), white-balanced: the model's chromaticities are
    // relative to about CIE illuminant C (its horizon at noon sits there), which sRGB's D65 matrix alone
    // draws pink; each row is divided by illuminant C's sRGB (1.053, 0.974, 1.100) (sky_model.cpp).
    float Y = max(Yxy.x, 0.0);
    float X = Yxy.y / Yxy.z * Y;
    float Z = (1.0 - Yxy.y - Yxy.z) / Yxy.z * Y;
    vec3 rgb = mat3(3.0775, -0.9948, 0.0506, -1.4598, 1.9259, -0.1855, -0.4735, 0.0426, 0.9609) * vec3(X, Y, Z);
    return max(rgb, vec3(0.0));
}
