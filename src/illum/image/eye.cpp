#include "image/eye.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace illum {

namespace {

// Machado, Oliveira & Fernandes, "A Physiologically-based Model for Simulation of Color Vision
// Deficiency", IEEE TVCG 15(6), 2009, pp. 1291-1298: the simulation matrices Phi_CVD of its
// supplementary table (www.inf.ufrgs.br/~oliveira/pubs_files/CVD_Simulation/
// CVD_Simulation.html), for severities 0, 0.1, ..., 1, on linear RGB. Severity 1 of each is the
// dichromacy (protanopia, deuteranopia, tritanopia). Checked entry by entry against the copies
// in colorspacious (cvd.py) and colour-science (colour/blindness/datasets/machado2010.py); each
// row sums to 1 within 1e-6, so white and greys are kept (eye_test checks both).
using MachadoTable = std::array<RgbMatrix, 11>;

constexpr MachadoTable kMachadoProtan = {{
    {{{1.000000f, 0.000000f, -0.000000f},
      {0.000000f, 1.000000f, 0.000000f},
      {-0.000000f, -0.000000f, 1.000000f}}},
    {{{0.856167f, 0.182038f, -0.038205f},
      {0.029342f, 0.955115f, 0.015544f},
      {-0.002880f, -0.001563f, 1.004443f}}},
    {{{0.734766f, 0.334872f, -0.069637f},
      {0.051840f, 0.919198f, 0.028963f},
      {-0.004928f, -0.004209f, 1.009137f}}},
    {{{0.630323f, 0.465641f, -0.095964f},
      {0.069181f, 0.890046f, 0.040773f},
      {-0.006308f, -0.007724f, 1.014032f}}},
    {{{0.539009f, 0.579343f, -0.118352f},
      {0.082546f, 0.866121f, 0.051332f},
      {-0.007136f, -0.011959f, 1.019095f}}},
    {{{0.458064f, 0.679578f, -0.137642f},
      {0.092785f, 0.846313f, 0.060902f},
      {-0.007494f, -0.016807f, 1.024301f}}},
    {{{0.385450f, 0.769005f, -0.154455f},
      {0.100526f, 0.829802f, 0.069673f},
      {-0.007442f, -0.022190f, 1.029632f}}},
    {{{0.319627f, 0.849633f, -0.169261f},
      {0.106241f, 0.815969f, 0.077790f},
      {-0.007025f, -0.028051f, 1.035076f}}},
    {{{0.259411f, 0.923008f, -0.182420f},
      {0.110296f, 0.804340f, 0.085364f},
      {-0.006276f, -0.034346f, 1.040622f}}},
    {{{0.203876f, 0.990338f, -0.194214f},
      {0.112975f, 0.794542f, 0.092483f},
      {-0.005222f, -0.041043f, 1.046265f}}},
    {{{0.152286f, 1.052583f, -0.204868f},
      {0.114503f, 0.786281f, 0.099216f},
      {-0.003882f, -0.048116f, 1.051998f}}},
}};

constexpr MachadoTable kMachadoDeutan = {{
    {{{1.000000f, 0.000000f, -0.000000f},
      {0.000000f, 1.000000f, 0.000000f},
      {-0.000000f, -0.000000f, 1.000000f}}},
    {{{0.866435f, 0.177704f, -0.044139f},
      {0.049567f, 0.939063f, 0.011370f},
      {-0.003453f, 0.007233f, 0.996220f}}},
    {{{0.760729f, 0.319078f, -0.079807f},
      {0.090568f, 0.889315f, 0.020117f},
      {-0.006027f, 0.013325f, 0.992702f}}},
    {{{0.675425f, 0.433850f, -0.109275f},
      {0.125303f, 0.847755f, 0.026942f},
      {-0.007950f, 0.018572f, 0.989378f}}},
    {{{0.605511f, 0.528560f, -0.134071f},
      {0.155318f, 0.812366f, 0.032316f},
      {-0.009376f, 0.023176f, 0.986200f}}},
    {{{0.547494f, 0.607765f, -0.155259f},
      {0.181692f, 0.781742f, 0.036566f},
      {-0.010410f, 0.027275f, 0.983136f}}},
    {{{0.498864f, 0.674741f, -0.173604f},
      {0.205199f, 0.754872f, 0.039929f},
      {-0.011131f, 0.030969f, 0.980162f}}},
    {{{0.457771f, 0.731899f, -0.189670f},
      {0.226409f, 0.731012f, 0.042579f},
      {-0.011595f, 0.034333f, 0.977261f}}},
    {{{0.422823f, 0.781057f, -0.203881f},
      {0.245752f, 0.709602f, 0.044646f},
      {-0.011843f, 0.037423f, 0.974421f}}},
    {{{0.392952f, 0.823610f, -0.216562f},
      {0.263559f, 0.690210f, 0.046232f},
      {-0.011910f, 0.040281f, 0.971630f}}},
    {{{0.367322f, 0.860646f, -0.227968f},
      {0.280085f, 0.672501f, 0.047413f},
      {-0.011820f, 0.042940f, 0.968881f}}},
}};

constexpr MachadoTable kMachadoTritan = {{
    {{{1.000000f, 0.000000f, -0.000000f},
      {0.000000f, 1.000000f, 0.000000f},
      {-0.000000f, -0.000000f, 1.000000f}}},
    {{{0.926670f, 0.092514f, -0.019184f},
      {0.021191f, 0.964503f, 0.014306f},
      {0.008437f, 0.054813f, 0.936750f}}},
    {{{0.895720f, 0.133330f, -0.029050f},
      {0.029997f, 0.945400f, 0.024603f},
      {0.013027f, 0.104707f, 0.882266f}}},
    {{{0.905871f, 0.127791f, -0.033662f},
      {0.026856f, 0.941251f, 0.031893f},
      {0.013410f, 0.148296f, 0.838294f}}},
    {{{0.948035f, 0.089490f, -0.037526f},
      {0.014364f, 0.946792f, 0.038844f},
      {0.010853f, 0.193991f, 0.795156f}}},
    {{{1.017277f, 0.027029f, -0.044306f},
      {-0.006113f, 0.958479f, 0.047634f},
      {0.006379f, 0.248708f, 0.744913f}}},
    {{{1.104996f, -0.046633f, -0.058363f},
      {-0.032137f, 0.971635f, 0.060503f},
      {0.001336f, 0.317922f, 0.680742f}}},
    {{{1.193214f, -0.109812f, -0.083402f},
      {-0.058496f, 0.979410f, 0.079086f},
      {-0.002346f, 0.403492f, 0.598854f}}},
    {{{1.257728f, -0.139648f, -0.118081f},
      {-0.078003f, 0.975409f, 0.102594f},
      {-0.003316f, 0.501214f, 0.502102f}}},
    {{{1.278864f, -0.125333f, -0.153531f},
      {-0.084748f, 0.957674f, 0.127074f},
      {-0.000989f, 0.601151f, 0.399838f}}},
    {{{1.255528f, -0.076749f, -0.178779f},
      {-0.078411f, 0.930809f, 0.147602f},
      {0.004733f, 0.691367f, 0.303900f}}},
}};

// Brettel, Viénot & Mollon, "Computerized simulation of color appearance for dichromats", JOSA A
// 14(10), 1997, pp. 2647-2655. The paper gives the method: in LMS space, replace the missing
// cone's response by a projection onto one of two half-planes through the neutral axis and an
// anchor stimulus (475 and 575 nm for protans and deutans, 485 and 660 nm for tritans), chosen
// by the colour's side of the plane between them. These are that method evaluated for linear
// sRGB by Nicolas Burrus in libDaltonLens (public domain; libDaltonLens.c, brettel_*_params, as
// daltonlens-python's Simulator_Brettel1997 computes them): sRGB to CIE XYZ, Smith & Pokorny 1975
// cone fundamentals, the display's white as the neutral axis; each projection composed with
// the conversions into one matrix on linear RGB, and the plane's normal given in RGB. Rounded to
// 5 decimals: each row sums to 1 within 1e-5 and each normal is orthogonal to white.
constexpr BrettelProjection kBrettelProtan = {{{{0.14980f, 1.19548f, -0.34528f},
                                                {0.10764f, 0.84864f, 0.04372f},
                                                {0.00384f, -0.00540f, 1.00156f}}},
                                              {{{0.14570f, 1.16172f, -0.30742f},
                                                {0.10816f, 0.85291f, 0.03892f},
                                                {0.00386f, -0.00524f, 1.00139f}}},
                                              {0.00048f, 0.00393f, -0.00441f}};

constexpr BrettelProjection kBrettelDeutan = {{{{0.36477f, 0.86381f, -0.22858f},
                                                {0.26294f, 0.64245f, 0.09462f},
                                                {-0.02006f, 0.02728f, 0.99278f}}},
                                              {{{0.37298f, 0.88166f, -0.25464f},
                                                {0.25954f, 0.63506f, 0.10540f},
                                                {-0.01980f, 0.02784f, 0.99196f}}},
                                              {-0.00281f, -0.00611f, 0.00892f}};

constexpr BrettelProjection kBrettelTritan = {{{{1.01277f, 0.13548f, -0.14826f},
                                                {-0.01243f, 0.86812f, 0.14431f},
                                                {0.07589f, 0.80500f, 0.11911f}}},
                                              {{{0.93678f, 0.18979f, -0.12657f},
                                                {0.06154f, 0.81526f, 0.12320f},
                                                {-0.37562f, 1.12767f, 0.24796f}}},
                                              {0.03901f, -0.02788f, -0.01113f}};

Colour times(const RgbMatrix& m, Colour c) {
    return {m[0][0] * c.r + m[0][1] * c.g + m[0][2] * c.b,
            m[1][0] * c.r + m[1][1] * c.g + m[1][2] * c.b,
            m[2][0] * c.r + m[2][1] * c.g + m[2][2] * c.b};
}

Cone coneOf(Vision vision) {
    switch (vision) {
    case Vision::Protanopia:
    case Vision::Protanomaly: return Cone::L;
    case Vision::Deuteranopia:
    case Vision::Deuteranomaly: return Cone::M;
    default: return Cone::S;
    }
}

} // namespace

bool takesSeverity(Vision vision) {
    return vision == Vision::Protanomaly || vision == Vision::Deuteranomaly ||
           vision == Vision::Tritanomaly;
}

bool brettelSimulates(Vision vision) {
    return vision == Vision::Protanopia || vision == Vision::Deuteranopia ||
           vision == Vision::Tritanopia;
}

EyeProblem eyeProblem(const Eye& eye) {
    if (takesSeverity(eye.vision) && !eye.severity)
        return {"vision", "protanomaly, deuteranomaly and tritanomaly need a severity from 0 to 1 "
                          "(\"severity\", or --vision NAME:SEVERITY)"};
    if (!takesSeverity(eye.vision) && eye.severity)
        return {"severity", "only protanomaly, deuteranomaly and tritanomaly take a severity "
                            "(protanopia, deuteranopia and tritanopia are their severity 1)"};
    // Normal vision is the render itself under either model.
    if (eye.model == VisionModel::Brettel && eye.vision != Vision::Normal &&
        !brettelSimulates(eye.vision))
        return {"model", "the brettel model simulates the dichromacies only (protanopia, "
                         "deuteranopia, tritanopia); use machado for the others"};
    return {};
}

RgbMatrix machadoMatrix(Cone cone, float severity) {
    ILLUM_CHECK(severity >= 0 && severity <= 1);
    const MachadoTable& table = cone == Cone::L   ? kMachadoProtan
                                : cone == Cone::M ? kMachadoDeutan
                                                  : kMachadoTritan;
    // Between the two published severities nearest, as the paper's authors interpolate.
    const float steps = severity * 10;
    const int below = std::min(int(std::floor(steps)), 9);
    const float t = steps - float(below);
    RgbMatrix m{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m[i][j] = (1 - t) * table[below][i][j] + t * table[below + 1][i][j];
    return m;
}

const BrettelProjection& brettelProjection(Cone cone) {
    return cone == Cone::L ? kBrettelProtan : cone == Cone::M ? kBrettelDeutan : kBrettelTritan;
}

VisionSimulation::VisionSimulation(const Eye& eye) {
    switch (eye.vision) {
    case Vision::Normal: return;
    case Vision::Achromatopsia:
        m_kind = Kind::Matrix;
        for (auto& row : m_matrix)
            row = {kRec709Luminance.r, kRec709Luminance.g, kRec709Luminance.b};
        return;
    default: break;
    }
    if (eye.model == VisionModel::Brettel) {
        ILLUM_CHECK(brettelSimulates(eye.vision));
        m_kind = Kind::TwoPlanes;
        m_planes = &brettelProjection(coneOf(eye.vision));
        return;
    }
    const float severity = takesSeverity(eye.vision) ? eye.severity.value() : 1.0f;
    if (severity == 0)
        return;
    m_kind = Kind::Matrix;
    m_matrix = machadoMatrix(coneOf(eye.vision), severity);
}

Colour VisionSimulation::operator()(Colour linear) const {
    Colour seen = linear;
    if (m_kind == Kind::Matrix)
        seen = times(m_matrix, linear);
    else if (m_kind == Kind::TwoPlanes)
        seen = times(glm::dot(m_planes->separationNormal, linear) >= 0 ? m_planes->first
                                                                       : m_planes->second,
                     linear);
    return glm::clamp(seen, 0.0f, 1.0f);
}

void applyEyeFilter(Colour* pixels, std::size_t count, Colour filter) {
    for (std::size_t i = 0; i < count; ++i)
        pixels[i] *= filter;
}

void applyVision(Colour* pixels, std::size_t count, const VisionSimulation& simulation) {
    if (simulation.identity())
        return;
    for (std::size_t i = 0; i < count; ++i)
        pixels[i] = simulation(pixels[i]);
}

} // namespace illum
