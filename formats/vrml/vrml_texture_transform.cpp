#include "formats/vrml/vrml_texture_transform.h"

#include "formats/vrml/vrml_texture.h"

#include <cmath>
#include <limits>
#include <vector>

namespace facet::vrml {

// The search: the rotation from atan2 (with sx >= 0, or half a turn away with sx < 0, and up
// to two whole turns either way, as a file may give any angle); scale and offset within
// kSteps float steps of their estimates; the offset split into translation and center four
// ways (T = u; C = 0; C = -u; T = 0). Each candidate is evaluated through
// textureTransformMatrix() in float, as the reader evaluates it, and the search stops at the
// first exact match; rows whose angle's cosine exceeds 1e-5 are not orthogonal (a shear).

namespace {

// Sum of the differences in the entries that reach a 2D texture: s' and t' rows, columns s, t
// and the constant (`withOffset`: the constant too).
double mismatch(const glm::mat4& a, const glm::mat4& b, bool withOffset) {
    double e = 0;
    for (int column : {0, 1, 3}) {
        if (column == 3 && !withOffset) continue;
        for (int row : {0, 1}) e += std::abs(double(a[column][row]) - double(b[column][row]));
    }
    return e;
}

float stepped(float x, int steps) {
    const float inf = std::numeric_limits<float>::infinity();
    for (; steps > 0; --steps) x = std::nextafter(x, inf);
    for (; steps < 0; ++steps) x = std::nextafter(x, -inf);
    return x;
}

constexpr int kSteps = 2; // float steps searched on each side of an estimate

} // namespace

std::optional<TextureTransformFields> textureTransformFields(const glm::mat4& m) {
    // s' = a s + b t + u.s, t' = c s + d t + u.t (glm: m[column][row]).
    const double a = m[0][0], b = m[1][0], c = m[0][1], d = m[1][1];
    const glm::vec2 u(m[3][0], m[3][1]);
    if (m[0][3] != 0 || m[1][3] != 0 || m[3][3] != 1) return std::nullopt;
    for (double v : {a, b, c, d, double(u.x), double(u.y)})
        if (!std::isfinite(v)) return std::nullopt;
    const double row1 = std::hypot(a, b), row2 = std::hypot(c, d);
    if (std::abs(a * c + b * d) > 1e-5 * row1 * row2) return std::nullopt;

    // 6.49: S x R = [sx cos, -sx sin; sy sin, sy cos]: rotation angle with sx >= 0, or the
    // angle half a turn away with sx < 0 (both are searched: the file may have said either).
    std::vector<TextureTransformFields> estimates(1);
    estimates[0].scale = glm::vec2(float(a), float(d));
    if (b != 0 || c != 0) {
        const double angle = row1 > 0 ? std::atan2(-b, a) : std::atan2(c, d);
        const double pi = 3.14159265358979323846;
        estimates.clear();
        // The file's angle may lie outside (-pi, pi]: whole turns are tried too, nearest first.
        std::vector<double> angles;
        for (int turns : {0, 1, -1, 2, -2})
            for (double r : {angle, angle > 0 ? angle - pi : angle + pi})
                angles.push_back(r + 2 * pi * turns);
        for (double r : angles) {
            TextureTransformFields f;
            f.rotation = float(r);
            f.scale = glm::vec2(float(a * std::cos(r) - b * std::sin(r)),
                                float(c * std::sin(r) + d * std::cos(r)));
            estimates.push_back(f);
        }
    }
    const glm::vec2 zero(0.0f);
    auto linearError = [&](const TextureTransformFields& f) {
        return mismatch(textureTransformMatrix(zero, f.rotation, f.scale, zero), m, false);
    };
    TextureTransformFields best = estimates[0];
    double bestError = linearError(best);
    for (const TextureTransformFields& estimate : estimates) {
        const int rotationSteps = estimate.rotation == 0 ? 0 : kSteps;
        for (int i = -rotationSteps; i <= rotationSteps && bestError > 0; ++i)
            for (int j = -kSteps; j <= kSteps && bestError > 0; ++j)
                for (int k = -kSteps; k <= kSteps && bestError > 0; ++k) {
                    TextureTransformFields f = estimate;
                    f.rotation = stepped(estimate.rotation, i);
                    f.scale = glm::vec2(stepped(estimate.scale.x, j), stepped(estimate.scale.y, k));
                    if (double e = linearError(f); e < bestError) best = f, bestError = e;
                }
    }
    if (u == zero) return best;

    // The offset u: the reader multiplies -C x S x R x C x T left to right, so which split into
    // T and C gives exactly u depends on rounding. T = u alone is exact when S x R = I.
    auto error = [&](const TextureTransformFields& f) {
        return mismatch(textureTransformMatrix(f.translation, f.rotation, f.scale, f.center), m,
                        true);
    };
    const TextureTransformFields linear = best;
    best.translation = u;
    bestError = error(best);
    auto consider = [&](glm::vec2 translation, glm::vec2 center) {
        if (bestError == 0) return;
        TextureTransformFields f = linear;
        f.translation = translation;
        f.center = center;
        if (double e = error(f); e < bestError) best = f, bestError = e;
    };
    const glm::dmat2 l(
        glm::mat2(textureTransformMatrix(zero, linear.rotation, linear.scale, zero)));
    // T = 0: the offset is (L - I) C.
    const glm::dmat2 shift = l - glm::dmat2(1.0);
    std::vector<glm::vec2> centers{zero, -u};
    if (glm::determinant(shift) != 0) {
        const glm::vec2 center(glm::inverse(shift) * glm::dvec2(u));
        for (int j = -kSteps; j <= kSteps; ++j)
            for (int k = -kSteps; k <= kSteps; ++k)
                consider(zero, glm::vec2(stepped(center.x, j), stepped(center.y, k)));
        centers.push_back(center);
    }
    // A center C, then T = L^-1 (u - the offset C leaves).
    for (glm::vec2 center : centers) {
        consider(u, center);
        if (glm::determinant(l) == 0) continue;
        const glm::vec2 left(
            textureTransformMatrix(zero, linear.rotation, linear.scale, center)[3]);
        const glm::vec2 t(glm::inverse(l) * (glm::dvec2(u) - glm::dvec2(left)));
        for (int j = -kSteps; j <= kSteps; ++j)
            for (int k = -kSteps; k <= kSteps; ++k)
                consider(glm::vec2(stepped(t.x, j), stepped(t.y, k)), center);
    }
    return best;
}

} // namespace facet::vrml
