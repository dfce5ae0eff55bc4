#include "raster/texture.h"

#include "raster/simd.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace facet {

int componentCount(TextureFormat format) {
    switch (format) {
    case TextureFormat::Luminance:
        return 1;
    case TextureFormat::LuminanceAlpha:
        return 2;
    case TextureFormat::Rgb:
        return 3;
    case TextureFormat::Rgba:
        return 4;
    }
    return 4;
}

Texture makeTexture(int width, int height, TextureFormat format,
                    std::span<const std::uint8_t> texels) {
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("makeTexture: width and height must be positive");
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    const int n = componentCount(format);
    if (texels.size() != count * static_cast<std::size_t>(n))
        throw std::invalid_argument("makeTexture: texel bytes do not match width * height * "
                                    "components");
    Texture texture;
    texture.format = format;
    TextureLevel& level = texture.levels.emplace_back();
    level.width = width;
    level.height = height;
    level.texels.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint8_t* p = texels.data() + i * static_cast<std::size_t>(n);
        switch (format) {
        case TextureFormat::Luminance:
            level.texels[i] = {p[0], p[0], p[0], 255};
            break;
        case TextureFormat::LuminanceAlpha:
            level.texels[i] = {p[0], p[0], p[0], p[1]};
            break;
        case TextureFormat::Rgb:
            level.texels[i] = {p[0], p[1], p[2], 255};
            break;
        case TextureFormat::Rgba:
            level.texels[i] = {p[0], p[1], p[2], p[3]};
            break;
        }
    }
    return texture;
}

int fullMipCount(int width, int height) {
    int levels = 1;
    for (int size = std::max(width, height); size > 1; size /= 2) ++levels;
    return levels;
}

void buildMipmaps(Texture& texture) {
    if (texture.levels.empty()) return;
    texture.levels.resize(1);
    while (texture.levels.back().width > 1 || texture.levels.back().height > 1) {
        const TextureLevel& src = texture.levels.back();
        TextureLevel dst;
        dst.width = std::max(1, src.width / 2);
        dst.height = std::max(1, src.height / 2);
        dst.texels.resize(static_cast<std::size_t>(dst.width) * dst.height);
        // Mesa's glGenerateMipmap on llvmpipe (st_generate_mipmap -> util_gen_mipmap): a blit of
        // level l onto level l + 1 with GL_LINEAR, clamped to the edge: destination texel (x, y)
        // samples its centre s = (x + 1/2) / w', t = (y + 1/2) / h' (eq. 3.27's weights), in two
        // 8-bit stages as llvmpipe's blit does: along x within each of the two rows, each result
        // rounded half up, then between the rows. For even sizes every weight is 1/2:
        // ((a + b + 1) >> 1 + (c + d + 1) >> 1 + 1) >> 1.
        const float scaleX = float(src.width) / float(dst.width);
        const float scaleY = float(src.height) / float(dst.height);
        auto lerp8 = [](glm::vec4 a, glm::vec4 b, float w) {
            return glm::floor(a * (1.0f - w) + b * w + 0.5f);
        };
        for (int y = 0; y < dst.height; ++y) {
            const float v = (float(y) + 0.5f) * scaleY - 0.5f;
            const int j = static_cast<int>(std::floor(v));
            const float beta = v - float(j);
            const int j0 = std::clamp(j, 0, src.height - 1);
            const int j1 = std::clamp(j + 1, 0, src.height - 1);
            for (int x = 0; x < dst.width; ++x) {
                const float u = (float(x) + 0.5f) * scaleX - 0.5f;
                const int i = static_cast<int>(std::floor(u));
                const float alpha = u - float(i);
                const int i0 = std::clamp(i, 0, src.width - 1);
                const int i1 = std::clamp(i + 1, 0, src.width - 1);
                auto texel = [&](int ti, int tj) {
                    return glm::vec4(src.texels[static_cast<std::size_t>(tj) * src.width + ti]);
                };
                const glm::vec4 row0 = lerp8(texel(i0, j0), texel(i1, j0), alpha);
                const glm::vec4 row1 = lerp8(texel(i0, j1), texel(i1, j1), alpha);
                dst.texels[static_cast<std::size_t>(y) * dst.width + x] =
                    glm::u8vec4(lerp8(row0, row1, beta));
            }
        }
        texture.levels.push_back(std::move(dst));
    }
}

namespace {

bool mipmapping(TextureFilter filter) {
    return filter != TextureFilter::Nearest && filter != TextureFilter::Linear;
}

} // namespace

bool textureComplete(const Texture& texture, TextureFilter minFilter) {
    if (texture.levels.empty()) return false;
    const TextureLevel& base = texture.levels[0];
    if (base.width <= 0 || base.height <= 0 ||
        base.texels.size() != static_cast<std::size_t>(base.width) * base.height)
        return false;
    if (!mipmapping(minFilter)) return true;
    const int count = fullMipCount(base.width, base.height);
    if (static_cast<int>(texture.levels.size()) < count) return false;
    for (int l = 1; l < count; ++l) {
        const TextureLevel& level = texture.levels[static_cast<std::size_t>(l)];
        if (level.width != std::max(1, base.width >> l) ||
            level.height != std::max(1, base.height >> l) ||
            level.texels.size() != static_cast<std::size_t>(level.width) * level.height)
            return false;
    }
    return true;
}

float log2Deterministic(float x) {
    // x = m * 2^e with m in [sqrt(1/2), sqrt(2)); log2(m) = 2/ln2 * atanh((m - 1) / (m + 1)) by
    // its series (|t| <= 0.1716: five terms reach float precision). IEEE operations only.
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    int e = static_cast<int>((bits >> 23) & 0xffu) - 127;
    bits = (bits & 0x7fffffu) | 0x3f800000u;
    float m;
    std::memcpy(&m, &bits, sizeof m);
    if (m > 1.41421356f) {
        m *= 0.5f;
        ++e;
    }
    const float t = (m - 1.0f) / (m + 1.0f);
    const float t2 = t * t;
    const float series =
        t * (1.0f + t2 * (1.0f / 3 + t2 * (1.0f / 5 + t2 * (1.0f / 7 + t2 * (1.0f / 9)))));
    return float(e) + series * 2.88539008f;
}

float textureLambda(const TextureLevel& base, glm::vec2 dstDx, glm::vec2 dstDy) {
    const float w = float(base.width), h = float(base.height);
    const float dudx = dstDx.x * w, dvdx = dstDx.y * h;
    const float dudy = dstDy.x * w, dvdy = dstDy.y * h;
    // rho^2 = max of the squared lengths; lambda = log2(rho) = log2(rho^2) / 2 (as llvmpipe
    // without GALLIVM_PERF=rho_approx, which is the default).
    const float rho2 = std::max(dudx * dudx + dvdx * dvdx, dudy * dudy + dvdy * dvdy);
    if (!(rho2 > 0.0f)) return -1000.0f;
    if (!(rho2 < 3.0e38f)) return 1000.0f; // infinite or NaN derivatives: the smallest level
    return 0.5f * log2Deterministic(rho2);
}

namespace {

// The border colour as a texel of the texture's base format (3.8.8: it is converted like a
// texel of that format).
glm::vec4 borderTexel(TextureFormat format, glm::vec4 border) {
    border = glm::clamp(border, 0.0f, 1.0f);
    switch (format) {
    case TextureFormat::Luminance:
        return {border.r, border.r, border.r, 1.0f};
    case TextureFormat::LuminanceAlpha:
        return {border.r, border.r, border.r, border.a};
    case TextureFormat::Rgb:
        return {border.r, border.g, border.b, 1.0f};
    case TextureFormat::Rgba:
        break;
    }
    return border;
}

typedef std::uint8_t U8x4 __attribute__((vector_size(4)));
static_assert(sizeof(glm::u8vec4) == 4, "texels are read as four packed bytes");

glm::vec4 texelAt(const TextureLevel& level, int i, int j) {
    const glm::u8vec4 t = level.texels[static_cast<std::size_t>(j) * level.width + i];
    return glm::vec4(t) * (1.0f / 255.0f);
}

// floor(x) as an int for |x| well inside the int range (texture coordinates beyond 2^24 texels
// are meaningless in single precision anyway; clamped so the conversion is defined).
int floorToInt(float x) {
    x = std::clamp(x, -1.0e9f, 1.0e9f);
    return static_cast<int>(std::floor(x));
}

// 3.8.7 for one axis of a level of `size` texels: Repeat ignores the integer part of s (so
// u = frac(s) N lies in [0, N)), ClampToEdge clamps s to [1/(2N), 1 - 1/(2N)], Clamp to [0, 1].
// Index wraps are then compares, not divisions: for Repeat the only indices outside [0, N) that
// filtering forms are -1 and N.
inline float wrapCoordinate(TextureWrap wrap, float s, int size) {
    switch (wrap) {
    case TextureWrap::Repeat:
        return (s - std::floor(s)) * float(size);
    case TextureWrap::ClampToEdge: {
        const float half = 0.5f / float(size);
        return std::clamp(s, half, 1.0f - half) * float(size);
    }
    case TextureWrap::Clamp:
        return std::clamp(s, 0.0f, 1.0f) * float(size);
    }
    return s * float(size);
}

// Nearest (eq. 3.25): i = floor(u) in [0, N - 1] (u = N, from s = 1 or from rounding in
// frac(s) N, gives N - 1 except under Repeat, where it is texel 0 of the next repetition).
inline int nearestIndex(TextureWrap wrap, float u, int size) {
    int i = floorToInt(u);
    if (wrap == TextureWrap::Repeat && i >= size) i -= size;
    return std::clamp(i, 0, size - 1);
}

// Linear: i0 = floor(u - 1/2), i1 = i0 + 1, wrapped; Clamp leaves -1 and N (the border).
inline void linearIndices(TextureWrap wrap, float u, int size, int& i0, int& i1, float& alpha) {
    const float shifted = u - 0.5f;
    const int i = floorToInt(shifted);
    alpha = shifted - float(i);
    i0 = i;
    i1 = i + 1;
    switch (wrap) {
    case TextureWrap::Repeat:
        if (i0 < 0) i0 += size;
        if (i0 >= size) i0 -= size;
        if (i1 >= size) i1 -= size;
        break;
    case TextureWrap::ClampToEdge:
        i0 = std::clamp(i0, 0, size - 1);
        i1 = std::clamp(i1, 0, size - 1);
        break;
    case TextureWrap::Clamp:
        break;
    }
}

inline glm::vec4 nearest(const TextureLevel& l, const TextureSampler& sampler, float s, float t) {
    const int i = nearestIndex(sampler.wrapS, wrapCoordinate(sampler.wrapS, s, l.width), l.width);
    const int j = nearestIndex(sampler.wrapT, wrapCoordinate(sampler.wrapT, t, l.height), l.height);
    return texelAt(l, i, j);
}

inline glm::vec4 linear(const TextureLevel& l, TextureFormat format, const TextureSampler& sampler,
                        float s, float t) {
    int i0, i1, j0, j1;
    float alpha, beta;
    linearIndices(sampler.wrapS, wrapCoordinate(sampler.wrapS, s, l.width), l.width, i0, i1, alpha);
    linearIndices(sampler.wrapT, wrapCoordinate(sampler.wrapT, t, l.height), l.height, j0, j1,
                  beta);
    // Four-lane arithmetic (one lane per component), the same operations in the same order as
    // the vec4 form of eq. 3.27: (1-a)(1-b) t_i0j0 + a(1-b) t_i1j0 + (1-a)b t_i0j1 + ab t_i1j1.
    auto fetch = [&](int i, int j) {
        if (i < 0 || i >= l.width || j < 0 || j >= l.height) { // Clamp only
            const glm::vec4 b = borderTexel(format, sampler.borderColor);
            return Float4{b.r, b.g, b.b, b.a};
        }
        U8x4 texel;
        std::memcpy(&texel, &l.texels[static_cast<std::size_t>(j) * l.width + i], sizeof texel);
        return __builtin_convertvector(texel, Float4) * (1.0f / 255.0f);
    };
    const Float4 sum = (1.0f - alpha) * (1.0f - beta) * fetch(i0, j0) +
                       alpha * (1.0f - beta) * fetch(i1, j0) +
                       (1.0f - alpha) * beta * fetch(i0, j1) + alpha * beta * fetch(i1, j1);
    return {sum[0], sum[1], sum[2], sum[3]};
}

} // namespace

glm::vec4 sampleNearest(const Texture& texture, const TextureSampler& sampler, int level, float s,
                        float t) {
    return nearest(texture.levels[static_cast<std::size_t>(level)], sampler, s, t);
}

glm::vec4 sampleLinear(const Texture& texture, const TextureSampler& sampler, int level, float s,
                       float t) {
    return linear(texture.levels[static_cast<std::size_t>(level)], texture.format, sampler, s, t);
}

glm::vec4 sampleTexture(const Texture& texture, const TextureSampler& sampler, float s, float t,
                        float lambda) {
    const TextureFilter minFilter = sampler.minFilter;
    // 3.8.11: c = 0.5 when magnification is Linear and minification NEAREST_MIPMAP_*.
    const float c = (sampler.magFilter == TextureFilter::Linear &&
                     (minFilter == TextureFilter::NearestMipmapNearest ||
                      minFilter == TextureFilter::NearestMipmapLinear))
                        ? 0.5f
                        : 0.0f;
    auto filtered = [&](bool useLinear, int level) {
        const TextureLevel& l = texture.levels[static_cast<std::size_t>(level)];
        return useLinear ? linear(l, texture.format, sampler, s, t) : nearest(l, sampler, s, t);
    };
    if (!(lambda > c)) return filtered(sampler.magFilter == TextureFilter::Linear, 0);
    const int last = static_cast<int>(texture.levels.size()) - 1;
    switch (minFilter) {
    case TextureFilter::Nearest:
        return filtered(false, 0);
    case TextureFilter::Linear:
        return filtered(true, 0);
    case TextureFilter::NearestMipmapNearest:
    case TextureFilter::LinearMipmapNearest: {
        // 3.8.9: d = ceil(lambda + 1/2) - 1 for lambda > 1/2, else 0; at most the last level.
        const int d =
            lambda <= 0.5f
                ? 0
                : std::min(last, static_cast<int>(std::ceil(std::min(lambda, 1000.0f) + 0.5f)) - 1);
        return filtered(minFilter == TextureFilter::LinearMipmapNearest, d);
    }
    case TextureFilter::NearestMipmapLinear:
    case TextureFilter::LinearMipmapLinear: {
        const bool useLinear = minFilter == TextureFilter::LinearMipmapLinear;
        if (lambda >= float(last)) return filtered(useLinear, last);
        const int d1 = static_cast<int>(std::floor(lambda));
        const float frac = lambda - float(d1);
        const glm::vec4 t1 = filtered(useLinear, d1);
        const glm::vec4 t2 = filtered(useLinear, d1 + 1);
        return (1.0f - frac) * t1 + frac * t2; // eq. 3.28
    }
    }
    return filtered(false, 0);
}

} // namespace facet
