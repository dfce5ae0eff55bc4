// raster/texture_lanes.h: every lane gives the bits of the scalar functions of raster/texture.h
// and raster/framebuffer.h, on random and on edge-case inputs.
#include "raster/framebuffer.h"
#include "raster/texture_lanes.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <vector>

namespace facet::test {
namespace {

std::uint32_t bitsOf(float v) {
    std::uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

Texture randomTexture(std::mt19937& rng, int w, int h, TextureFormat format) {
    std::uniform_int_distribution<int> byte(0, 255);
    std::vector<std::uint8_t> bytes(std::size_t(w) * h * componentCount(format));
    for (auto& b : bytes) b = std::uint8_t(byte(rng));
    Texture t = makeTexture(w, h, format, bytes);
    buildMipmaps(t);
    return t;
}

TEST(TextureLanes, Log2MatchesLog2Deterministic) {
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> xs = {1.0f,     2.0f,     0.5f, 1.41421356f, 1.41421366f, 3.0e38f,
                             1.0e-38f, 1.0e-44f, 7.0f, 1000.0f,     inf};
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> exponent(-40.0f, 40.0f);
    for (int i = 0; i < 2000; ++i) xs.push_back(std::exp2(exponent(rng)));
    while (xs.size() % kLanes) xs.push_back(1.0f);
    for (std::size_t i = 0; i < xs.size(); i += kLanes) {
        FloatLanes x;
        for (int k = 0; k < kLanes; ++k) x[k] = xs[i + k];
        const FloatLanes got = log2Lanes(x);
        for (int k = 0; k < kLanes; ++k)
            ASSERT_EQ(bitsOf(got[k]), bitsOf(log2Deterministic(x[k]))) << x[k];
    }
}

TEST(TextureLanes, LambdaMatchesTextureLambda) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> d(-0.05f, 0.05f);
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    TextureLevel base;
    base.width = 256;
    base.height = 64;
    for (int i = 0; i < 500; ++i) {
        FloatLanes v[4];
        for (auto& lane : v)
            for (int k = 0; k < kLanes; ++k) lane[k] = d(rng);
        // Zero (magnification), infinite and NaN derivatives in some lanes.
        v[0][0] = v[1][0] = v[2][0] = v[3][0] = 0.0f;
        v[0][1] = inf;
        v[2][2] = nan;
        v[1][3] = 1.0e30f;
        const FloatLanes got = textureLambdaLanes(base, v[0], v[1], v[2], v[3]);
        for (int k = 0; k < kLanes; ++k)
            ASSERT_EQ(bitsOf(got[k]),
                      bitsOf(textureLambda(base, {v[0][k], v[1][k]}, {v[2][k], v[3][k]})));
    }
}

TEST(TextureLanes, SamplingMatchesSampleTextureForEveryFilterWrapAndFormat) {
    std::mt19937 rng(9);
    const TextureFormat formats[] = {TextureFormat::Luminance, TextureFormat::LuminanceAlpha,
                                     TextureFormat::Rgb, TextureFormat::Rgba};
    const int sizes[][2] = {{16, 16}, {5, 3}, {1, 1}, {2, 9}};
    std::uniform_real_distribution<float> coordinate(-2.5f, 2.5f), lambdaOf(-2.0f, 9.0f);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int compared = 0;
    for (int f = 0; f < 4; ++f) {
        const Texture texture = randomTexture(rng, sizes[f][0], sizes[f][1], formats[f]);
        const LevelTable table = makeLevelTable(texture);
        for (int filter = 0; filter < 6; ++filter)
            for (int mag = 0; mag < 2; ++mag)
                for (int wrap = 0; wrap < 9; ++wrap) {
                    TextureSampler sampler;
                    sampler.minFilter = TextureFilter(filter);
                    sampler.magFilter = mag ? TextureFilter::Linear : TextureFilter::Nearest;
                    sampler.wrapS = TextureWrap(wrap % 3);
                    sampler.wrapT = TextureWrap(wrap / 3);
                    sampler.borderColor = {unit(rng), unit(rng), 1.5f, unit(rng)};
                    for (int i = 0; i < 40; ++i) {
                        FloatLanes s, t, lambda;
                        for (int k = 0; k < kLanes; ++k) {
                            s[k] = coordinate(rng);
                            t[k] = coordinate(rng);
                            // Mixed levels in one vector, the level boundaries, the limits.
                            lambda[k] = (i % 4 == 0) ? float(k) * 0.25f : lambdaOf(rng);
                        }
                        lambda[7] = (i % 2) ? -1000.0f : 1000.0f;
                        s[6] = 1.0f;
                        t[6] = 0.0f;
                        const TexelLanes got = sampleTextureLanes(table, texture.format, sampler, s,
                                                                  t, lambda, IntLanes{} - 1);
                        for (int k = 0; k < kLanes; ++k) {
                            const glm::vec4 want =
                                sampleTexture(texture, sampler, s[k], t[k], lambda[k]);
                            ASSERT_EQ(bitsOf(got.r[k]), bitsOf(want.r));
                            ASSERT_EQ(bitsOf(got.g[k]), bitsOf(want.g));
                            ASSERT_EQ(bitsOf(got.b[k]), bitsOf(want.b));
                            ASSERT_EQ(bitsOf(got.a[k]), bitsOf(want.a));
                            ++compared;
                        }
                    }
                }
    }
    EXPECT_EQ(compared, 4 * 6 * 2 * 9 * 40 * kLanes);
}

TEST(TextureLanes, InactiveAndNonFiniteLanesStayInsideTheTexture) {
    std::mt19937 rng(10);
    const Texture texture = randomTexture(rng, 8, 8, TextureFormat::Rgba);
    const LevelTable table = makeLevelTable(texture);
    TextureSampler sampler;
    sampler.minFilter = TextureFilter::LinearMipmapLinear;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const FloatLanes s = {nan, inf, -inf, 1.0e30f, 0.5f, 0.5f, 0.5f, 0.5f};
    const FloatLanes t = {0.5f, 0.5f, 0.5f, 0.5f, nan, inf, -inf, -1.0e30f};
    const FloatLanes lambda = {0.5f, 1.5f, -1.0f, 2.0f, 0.0f, 3.5f, 1.0f, 2.5f};
    // Lane 7 inactive with a level beyond the chain: it must read level 0, not out of bounds.
    const TexelLanes got = sampleTextureLanes(table, texture.format, sampler, s, t,
                                              FloatLanes{lambda[0], lambda[1], lambda[2], lambda[3],
                                                         lambda[4], lambda[5], lambda[6], 1.0e9f},
                                              IntLanes{-1, -1, -1, -1, -1, -1, -1, 0});
    // The reads are what this pins (the sanitizer build sees one out of bounds); the values are
    // NaN where a weight is.
    for (int k = 0; k < kLanes; ++k)
        EXPECT_TRUE(std::isnan(got.a[k]) || (got.a[k] >= 0.0f && got.a[k] <= 1.0f)) << k;
}

TEST(TextureLanes, EnvironmentMatchesTextureEnvironment) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int mode = 0; mode < 5; ++mode)
        for (int format = 0; format < 4; ++format)
            for (int i = 0; i < 20; ++i) {
                ColorLanes f;
                TexelLanes tex;
                for (FloatLanes* v : {&f.r, &f.g, &f.b, &f.a, &tex.r, &tex.g, &tex.b, &tex.a})
                    for (int k = 0; k < kLanes; ++k) (*v)[k] = unit(rng);
                const glm::vec4 env{unit(rng), unit(rng), unit(rng), unit(rng)};
                const ColorLanes got = textureEnvironmentLanes(TextureEnvMode(mode),
                                                               TextureFormat(format), f, tex, env);
                for (int k = 0; k < kLanes; ++k) {
                    const glm::vec4 want =
                        textureEnvironment(TextureEnvMode(mode), TextureFormat(format),
                                           {f.r[k], f.g[k], f.b[k], f.a[k]},
                                           {tex.r[k], tex.g[k], tex.b[k], tex.a[k]}, env);
                    ASSERT_EQ(bitsOf(got.r[k]), bitsOf(want.r));
                    ASSERT_EQ(bitsOf(got.g[k]), bitsOf(want.g));
                    ASSERT_EQ(bitsOf(got.b[k]), bitsOf(want.b));
                    ASSERT_EQ(bitsOf(got.a[k]), bitsOf(want.a));
                }
            }
}

TEST(TextureLanes, PackMatchesPackRgba8) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const FloatLanes edge = {nan, -inf, -0.0f, 0.5f / 255.0f, 0.001960784f, 0.999f, 1.0f, inf};
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> wide(-0.2f, 1.2f);
    for (int i = 0; i < 200; ++i) {
        ColorLanes c;
        for (FloatLanes* v : {&c.r, &c.g, &c.b, &c.a})
            for (int k = 0; k < kLanes; ++k) (*v)[k] = i == 0 ? edge[k] : wide(rng);
        const IntLanes got = packRgba8Lanes(c);
        for (int k = 0; k < kLanes; ++k)
            ASSERT_EQ(std::uint32_t(got[k]), packRgba8({c.r[k], c.g[k], c.b[k], c.a[k]}));
    }
}

} // namespace
} // namespace facet::test
