// The lighting equation (2.14.1) against an independent double-precision evaluation written
// straight from PIPELINE.md, for directional, positional (attenuated), spot and local-viewer cases.
#include "raster/lighting.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace facet {
namespace {

using dvec3 = glm::dvec3;

glm::dvec4 referenceColor(const PipelineState& s, const Material& m, dvec3 V, dvec3 n) {
    dvec3 c = dvec3(m.emission) + dvec3(m.ambient) * dvec3(s.lightModel.ambient);
    for (const Light& l : s.lights) {
        if (!l.enabled) continue;
        dvec3 L;
        double att = 1, spot = 1;
        if (l.position.w != 0) {
            dvec3 P = dvec3(l.position) / double(l.position.w);
            double d = glm::length(P - V);
            L = (P - V) / d;
            att = 1.0 / (l.constantAttenuation + l.linearAttenuation * d +
                         l.quadraticAttenuation * d * d);
            if (l.spotCutoff != 180) {
                double cosA = glm::dot(-L, glm::normalize(dvec3(l.spotDirection)));
                spot = cosA >= std::cos(glm::radians(double(l.spotCutoff)))
                           ? std::pow(std::max(cosA, 0.0), l.spotExponent)
                           : 0.0;
            }
        } else {
            L = glm::normalize(dvec3(l.position));
        }
        dvec3 eyeDir = s.lightModel.localViewer ? glm::normalize(-V) : dvec3(0, 0, 1);
        dvec3 H = glm::normalize(L + eyeDir);
        double nl = glm::dot(n, L), nh = glm::dot(n, H);
        dvec3 term = dvec3(m.ambient) * dvec3(l.ambient);
        if (nl > 0) {
            term += nl * dvec3(m.diffuse) * dvec3(l.diffuse);
            if (nh > 0)
                term += std::pow(nh, double(m.shininess)) * dvec3(m.specular) * dvec3(l.specular);
        }
        c += att * spot * term;
    }
    return {glm::clamp(c, 0.0, 1.0), m.diffuse.a};
}

// One vertex through the 8-lane form (every lane the same vertex): the front colour, or with
// `back` the back side's (two-sided: lit with -n and the back material).
glm::vec4 litVertex(const LightingSetup& setup, glm::vec3 V, glm::vec3 n, glm::vec4 vc,
                    bool back = false) {
    const Vec3Lanes position{FloatLanes{} + V.x, FloatLanes{} + V.y, FloatLanes{} + V.z};
    const Vec3Lanes normal{FloatLanes{} + n.x, FloatLanes{} + n.y, FloatLanes{} + n.z};
    const Vec4Lanes color{FloatLanes{} + vc.r, FloatLanes{} + vc.g, FloatLanes{} + vc.b,
                          FloatLanes{} + vc.a};
    Vec4Lanes front, backSide;
    litColorsLanes(setup, position, normal, color, back, front, backSide);
    const Vec4Lanes& c = back ? backSide : front;
    return {c.r[0], c.g[0], c.b[0], c.a[0]};
}

Material brass() {
    Material m;
    m.ambient = {0.329412f, 0.223529f, 0.027451f, 1};
    m.diffuse = {0.780392f, 0.568627f, 0.113725f, 1};
    m.specular = {0.992157f, 0.941176f, 0.807843f, 1};
    m.shininess = 0.21794872f * 128;
    return m;
}

void expectMatchesReference(const PipelineState& s, int samples) {
    LightingSetup setup = prepareLighting(s);
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(-1, 1);
    int lit = 0;
    for (int i = 0; i < samples; ++i) {
        glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        glm::vec3 V(u(rng) * 2, u(rng) * 2, -3 + u(rng));
        glm::vec4 got = litVertex(setup, V, n, glm::vec4(1));
        glm::dvec4 want = referenceColor(s, s.frontMaterial, V, n);
        for (int k = 0; k < 4; ++k)
            ASSERT_NEAR(got[k], want[k], 1e-4) << "sample " << i << " channel " << k;
        lit += got.r > s.frontMaterial.ambient.r * 0.2f + 0.01f;
    }
    EXPECT_GT(lit, samples / 10) << "the scene hardly lights anything: the test would prove little";
}

TEST(Lighting, DefaultHeadlight) {
    PipelineState s;
    s.lights[0].enabled = true;
    s.frontMaterial = brass();
    expectMatchesReference(s, 2000);
}

TEST(Lighting, HeadlightOnNormalGivesClosedForm) {
    // n = (0,0,1) faces the headlight: c = a_m*a_s + d_m + s_m (n.H = 1).
    PipelineState s;
    s.lights[0].enabled = true;
    s.frontMaterial = brass();
    LightingSetup setup = prepareLighting(s);
    glm::vec4 c = litVertex(setup, {0, 0, -5}, {0, 0, 1}, glm::vec4(1));
    EXPECT_NEAR(c.r, std::min(1.0f, 0.329412f * 0.2f + 0.780392f + 0.992157f), 1e-6);
    EXPECT_NEAR(c.b, 0.027451f * 0.2f + 0.113725f + 0.807843f, 1e-6);
}

TEST(Lighting, PositionalWithAttenuation) {
    PipelineState s;
    s.lights[0].enabled = true;
    s.lights[0].position = {1, 2, 1, 1};
    s.lights[0].constantAttenuation = 0.5f;
    s.lights[0].linearAttenuation = 0.2f;
    s.lights[0].quadraticAttenuation = 0.05f;
    s.frontMaterial = brass();
    expectMatchesReference(s, 2000);
}

TEST(Lighting, SpotLight) {
    PipelineState s;
    s.lights[1].enabled = true;
    s.lights[1].diffuse = {1, 1, 1, 1};
    s.lights[1].specular = {1, 1, 1, 1};
    s.lights[1].position = {0, 0, 2, 1};
    s.lights[1].spotDirection = {0, 0, -1};
    s.lights[1].spotCutoff = 30;
    s.lights[1].spotExponent = 8;
    s.frontMaterial = brass();
    expectMatchesReference(s, 3000);
}

TEST(Lighting, LocalViewerAndSeveralLights) {
    PipelineState s;
    s.lightModel.localViewer = true;
    s.lights[0].enabled = true;
    s.lights[2].enabled = true;
    s.lights[2].diffuse = {0.3f, 0.6f, 0.9f, 1};
    s.lights[2].specular = {1, 1, 1, 1};
    s.lights[2].ambient = {0.1f, 0.1f, 0.1f, 1};
    s.lights[2].position = {-1, 1, 0.5f, 0};
    s.frontMaterial = brass();
    expectMatchesReference(s, 2000);
}

TEST(Lighting, ColorMaterialReplacesAmbientAndDiffuse) {
    PipelineState s;
    s.lights[0].enabled = true;
    s.colorMaterial = true;
    LightingSetup setup = prepareLighting(s);
    glm::vec4 vc(0.5f, 0.25f, 1.0f, 0.5f);
    glm::vec4 c = litVertex(setup, {0, 0, -5}, {0, 0, 1}, vc);
    // c = vc * a_s + vc * d_i (n.L = 1), specular 0.
    EXPECT_NEAR(c.r, 0.5f * 0.2f + 0.5f, 1e-6);
    EXPECT_NEAR(c.g, 0.25f * 0.2f + 0.25f, 1e-6);
    EXPECT_NEAR(c.b, 1.0f, 1e-6);
    EXPECT_NEAR(c.a, 0.5f, 1e-6);
}

TEST(Lighting, BackSideOfHeadlightGetsAmbientOnly) {
    PipelineState s;
    s.lights[0].enabled = true;
    LightingSetup setup = prepareLighting(s);
    glm::vec4 c = litVertex(setup, {0, 0, -5}, {0, 0, -1}, glm::vec4(1));
    EXPECT_NEAR(c.r, 0.2f * 0.2f, 1e-6); // a_m * a_s; light 0 ambient is black
}

} // namespace
} // namespace facet

namespace facet {
namespace {

TEST(Lighting, BackSideIsLitWithTheReversedNormalAndTheBackMaterial) {
    PipelineState s;
    s.lights[0].enabled = true;
    s.lights[3].enabled = true;
    s.lights[3].diffuse = {0.5f, 0.7f, 1, 1};
    s.lights[3].specular = {1, 1, 1, 1};
    s.lights[3].position = {1, 1, 1, 1};
    s.lights[3].spotCutoff = 60;
    s.lights[3].spotDirection = {-1, -1, -2};
    s.frontMaterial = brass();
    s.backMaterial.diffuse = {0.1f, 0.9f, 0.3f, 0.5f};
    s.backMaterial.specular = {0.5f, 0.5f, 0.5f, 1};
    s.backMaterial.shininess = 12;
    s.lightModel.twoSide = true;
    LightingSetup setup = prepareLighting(s);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1, 1);
    int lit = 0;
    for (int i = 0; i < 500; ++i) {
        glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        glm::vec3 V(u(rng), u(rng), -2 + u(rng));
        const glm::vec4 got = litVertex(setup, V, n, glm::vec4(1), true);
        const glm::dvec4 want = referenceColor(s, s.backMaterial, V, -glm::dvec3(n));
        for (int k = 0; k < 4; ++k) ASSERT_NEAR(got[k], want[k], 1e-4) << "sample " << i;
        lit += got.g > 0.2f;
    }
    EXPECT_GT(lit, 50);
}

} // namespace
} // namespace facet

namespace facet {
namespace {

// The 8-lane form the vertex stage runs, against the double-precision reference, for every light
// kind, colour material and two-sided lighting.
TEST(Lighting, LanesMatchTheReference) {
    PipelineState s;
    s.lights[0].enabled = true;
    s.lights[1].enabled = true;
    s.lights[1].diffuse = {0.4f, 0.8f, 0.3f, 1};
    s.lights[1].specular = {1, 1, 1, 1};
    s.lights[1].position = {1, 2, 1, 1};
    s.lights[1].constantAttenuation = 0.5f;
    s.lights[1].linearAttenuation = 0.2f;
    s.lights[1].quadraticAttenuation = 0.05f;
    s.lights[2].enabled = true;
    s.lights[2].diffuse = {1, 1, 1, 1};
    s.lights[2].specular = {1, 1, 1, 1};
    s.lights[2].position = {0, 0, 2, 1};
    s.lights[2].spotCutoff = 35;
    s.lights[2].spotExponent = 6;
    s.frontMaterial = brass();
    s.backMaterial.diffuse = {0.1f, 0.9f, 0.3f, 0.5f};
    s.backMaterial.specular = {0.5f, 0.5f, 0.5f, 1};
    s.backMaterial.shininess = 12;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1, 1);
    for (bool local : {false, true}) {
        s.lightModel.localViewer = local;
        LightingSetup setup = prepareLighting(s);
        for (int block = 0; block < 300; ++block) {
            Vec3Lanes V, n;
            Vec4Lanes vc{FloatLanes{} + 1, FloatLanes{} + 1, FloatLanes{} + 1, FloatLanes{} + 1};
            for (int k = 0; k < kLanes; ++k) {
                glm::vec3 nn = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
                n.x[k] = nn.x, n.y[k] = nn.y, n.z[k] = nn.z;
                V.x[k] = u(rng) * 2, V.y[k] = u(rng) * 2, V.z[k] = -3 + u(rng);
            }
            Vec4Lanes front, back;
            litColorsLanes(setup, V, n, vc, true, front, back);
            for (int k = 0; k < kLanes; ++k) {
                glm::dvec3 Vk(V.x[k], V.y[k], V.z[k]), nk(n.x[k], n.y[k], n.z[k]);
                glm::dvec4 f = referenceColor(s, s.frontMaterial, Vk, nk);
                glm::dvec4 b = referenceColor(s, s.backMaterial, Vk, -nk);
                ASSERT_NEAR(front.r[k], f.r, 1e-4);
                ASSERT_NEAR(front.g[k], f.g, 1e-4);
                ASSERT_NEAR(front.b[k], f.b, 1e-4);
                ASSERT_NEAR(front.a[k], f.a, 1e-6);
                ASSERT_NEAR(back.r[k], b.r, 1e-4);
                ASSERT_NEAR(back.g[k], b.g, 1e-4);
                ASSERT_NEAR(back.b[k], b.b, 1e-4);
                ASSERT_NEAR(back.a[k], b.a, 1e-6);
            }
        }
    }
}

TEST(Lighting, PowLanesIsAccurate) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> ux(0, 1), uy(0, 128);
    for (int i = 0; i < 20000; ++i) {
        FloatLanes x, y;
        for (int k = 0; k < kLanes; ++k) x[k] = ux(rng), y[k] = (k % 2) ? uy(rng) : ux(rng) * 3;
        FloatLanes p = powLanes(x, y);
        for (int k = 0; k < kLanes; ++k) {
            double want = std::pow(double(x[k]), double(y[k]));
            ASSERT_NEAR(p[k], want, 1e-7 + want * 4e-6) << x[k] << "^" << y[k];
        }
    }
    FloatLanes zero{}, one = zero + 1.0f;
    EXPECT_EQ(powLanes(zero, zero)[0], 1.0f);
    EXPECT_EQ(powLanes(zero, one)[0], 0.0f);
    EXPECT_EQ(powLanes(one, one * 77.0f)[0], 1.0f);
}

} // namespace
} // namespace facet
