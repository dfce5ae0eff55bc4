#include "formats/vrml/vrml_tokenizer.h"

#include "formats/io/file_io.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <fast_float/fast_float.h>
#include <limits>
#include <system_error>
#include <thread>

namespace facet::vrml {

namespace {

bool isDigit(unsigned char c) {
    return c >= '0' && c <= '9';
}

// ISO/IEC 14772-1 5.1.2: IdRestChars exclude 0x0-0x20, 0x22 " 0x23 # 0x27 ' 0x2c , 0x2e .
// 0x5b [ 0x5c \ 0x5d ] 0x7b { 0x7d } 0x7f.
bool isIdRest(unsigned char c, Version v) {
    if (c <= 0x20 || c == 0x7f) return false;
    switch (c) {
    case '"':
    case '#':
    case '\'':
    case ',':
    case '.':
    case '[':
    case '\\':
    case ']':
    case '{':
    case '}':
        return false;
    case '(':
    case ')':
    case '|':
        return v == Version::V2;
    default:
        return true;
    }
}

// IdFirstChar additionally excludes digits, + and -.
bool isIdFirst(unsigned char c, Version v) {
    return isIdRest(c, v) && !isDigit(c) && c != '+' && c != '-';
}

// Bytes that end a number token (and any token scanned to the next separator).
bool endsNumber(unsigned char ch) {
    return ch <= 0x20 || ch == ',' || ch == '#' || ch == '[' || ch == ']' || ch == '{' ||
           ch == '}' || ch == '"' || ch == ')' || ch == '|' || ch == '(';
}

// Powers of ten exactly representable in a double (10^22 is the last one).
constexpr double kExactPowersOf10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The magnitude of the plain decimal number at [p, end) (digits, optionally '.' and digits, at
// least one digit; no sign, no exponent) when it is exact: all digits form an integer below
// 2^53 and at most 22 follow the point. Then integer / 10^fraction is one correctly rounded
// IEEE division of two exact doubles (Clinger's fast path), the same double fast_float returns.
// Returns the end of the number, or nullptr when the number is not of that form (then the
// caller uses fast_float).
const char* parseExactDecimal(const char* p, const char* end, double& value) {
    std::uint64_t mantissa = 0;
    int digits = 0;
    while (p < end && isDigit(static_cast<unsigned char>(*p)) && digits < 19) {
        mantissa = mantissa * 10 + std::uint64_t(*p - '0');
        ++p;
        ++digits;
    }
    int fraction = 0;
    if (p < end && *p == '.') {
        ++p;
        while (p < end && isDigit(static_cast<unsigned char>(*p)) && digits < 19) {
            mantissa = mantissa * 10 + std::uint64_t(*p - '0');
            ++p;
            ++digits;
            ++fraction;
        }
    }
    if (digits == 0 || digits >= 19 || mantissa > (std::uint64_t(1) << 53) || fraction > 22)
        return nullptr;
    if (p < end && (*p == 'e' || *p == 'E' || *p == '.' || isDigit(static_cast<unsigned char>(*p))))
        return nullptr;
    value = double(mantissa) / kExactPowersOf10[fraction];
    return p;
}

// A run this long is a big array (MFVec3f points, coordIndex): from here on its vector grows by
// estimate, not by doubling (appendNumbers).
constexpr std::size_t kBigRun = 4096;

// Room for the rest of a big run before `out` is full again: restBytes, the bytes up to the
// next ']' (the list's end, or a bracket in a comment: then the estimate is short and the next
// full vector estimates again), at the bytes per number seen so far, plus an eighth. Never less
// than doubling, so growth stays geometric. Why: doubling a 40 MB array copies it and touches each
// of its pages afresh; reserveHuge() also makes the first touch one fault per 2 MiB instead of
// one per 4 KiB (about 15 us each on the virtual machines measured, docs/ARCHITECTURE.md).
void reserveRestOfRun(std::vector<double>& out, std::size_t runBytes, std::size_t runNumbers,
                      std::size_t restBytes) {
    const std::size_t estimate = restBytes / std::max<std::size_t>(1, runBytes / runNumbers);
    reserveHuge(out, out.size() + std::max(out.size(), estimate + estimate / 8 + 16));
}

} // namespace

std::string describe(const Token& token) {
    switch (token.kind) {
    case TokenKind::End:
        return "end of file";
    case TokenKind::String: {
        std::string s(token.text.substr(0, 24));
        return "string \"" + s + (token.text.size() > 24 ? "...\"" : "\"");
    }
    default: {
        std::string s;
        for (char ch : token.text.substr(0, 24)) {
            auto c = static_cast<unsigned char>(ch);
            s += (c >= 0x20 && c < 0x7f) ? ch : '?';
        }
        return "'" + s + "'";
    }
    }
}

bool parseHeader(std::string_view data, Header& header) {
    std::string_view line = data.substr(0, data.find_first_of("\r\n"));
    if (line.starts_with("#VRML V1.0 ascii"))
        header = {Version::V1, line};
    else if (line.starts_with("#VRML V2.0 utf8"))
        header = {Version::V2, line};
    else if (line.starts_with("#Inventor V2.1 ascii"))
        header = {Version::V1, line};
    else
        return false;
    return true;
}

Tokenizer::Tokenizer(std::string_view data, Version version) : data_(data), version_(version) {}

namespace {

// Where a scan is: offset, start of its line, lines begun since the scan's origin.
struct Cursor {
    std::size_t pos;
    std::size_t lineStart;
    std::uint32_t line;
};

void skipSpaceAt(std::string_view text, Cursor& at) {
    const char* const data = text.data();
    const std::size_t size = text.size();
    std::size_t pos = at.pos;
    while (pos < size) {
        char c = data[pos];
        if (c == ' ' || c == ',' || c == '\t' || c == '\f' || c == '\v') {
            ++pos;
        } else if (c == '\n' || c == '\r') {
            ++pos;
            if (c == '\r' && pos < size && data[pos] == '\n') ++pos;
            ++at.line;
            at.lineStart = pos;
        } else if (c == '#') {
            while (pos < size && data[pos] != '\n' && data[pos] != '\r') ++pos;
        } else {
            break;
        }
    }
    at.pos = pos;
}

// The plain decimal number at `first` (appendNumbers' rule): its end, nullptr when there is
// none (another token, a hex integer, a malformed number: the run ends there).
const char* plainNumberAt(const char* first, const char* dataEnd, double& value) {
    // The same test as scan(): a digit, or + - . followed by a digit (+ - also by '.' digit).
    const auto c = static_cast<unsigned char>(*first);
    bool number = isDigit(c);
    if (c == '+' || c == '-' || c == '.') {
        const char* i = first + 1;
        if (c != '.' && i < dataEnd && *i == '.') ++i;
        number = i < dataEnd && isDigit(static_cast<unsigned char>(*i));
    }
    if (!number) return nullptr;
    const bool negative = c == '-';
    const char* p = c == '+' || c == '-' ? first + 1 : first;
    // Hexadecimal integers take the general path.
    if (p + 1 < dataEnd && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) return nullptr;
    double v = 0;
    const char* last = parseExactDecimal(p, dataEnd, v);
    if (!last) {
        auto result = fast_float::from_chars(p, dataEnd, v);
        if (result.ec != std::errc()) return nullptr;
        last = result.ptr;
    }
    if (last < dataEnd && !endsNumber(static_cast<unsigned char>(*last))) return nullptr;
    value = negative ? -v : v;
    return last;
}

// Runs with this many bytes left to the next ']' when they pass kBigRun numbers are split:
// the part from a line start near the middle is scanned on a second thread.
constexpr std::size_t kParallelRunBytes = 4u << 20;

// The second half of a big run, scanned on its own thread from `from` (just after a line
// break, so not inside a comment, and a token boundary) as if the run had reached it: valid
// only if the run does reach it (appendNumbers checks). Lines are counted from `from`.
struct RunTail {
    Cursor from{};
    Cursor end{};
    std::vector<double> numbers;
    std::size_t lastEnd = 0;
    bool ok = false;
};

void scanRunTail(std::string_view text, RunTail& tail, std::size_t estimate) {
    try {
        reserveHuge(tail.numbers, estimate);
        Cursor at = tail.from;
        const char* const dataEnd = text.data() + text.size();
        for (;;) {
            skipSpaceAt(text, at);
            if (at.pos >= text.size()) break;
            double v = 0;
            const char* last = plainNumberAt(text.data() + at.pos, dataEnd, v);
            if (!last) break;
            tail.numbers.push_back(v);
            at.pos = std::size_t(last - text.data());
            tail.lastEnd = at.pos;
        }
        tail.end = at;
        tail.ok = true;
    } catch (const std::exception&) {
        tail.ok = false; // appendNumbers scans that part itself
    }
}

// Starts `thread` on the second half of a run when what is left of it (restBytes from text
// offset pos to the next ']') is big: from the first line start after its middle.
void startRunTail(std::string_view text, std::size_t pos, std::size_t restBytes,
                  std::size_t runNumbers, std::size_t runBytes, RunTail& tail,
                  std::jthread& thread) {
    if (restBytes < kParallelRunBytes || std::thread::hardware_concurrency() < 2) return;
    const std::size_t middle = pos + restBytes / 2;
    const void* lineEnd = std::memchr(text.data() + middle, '\n', pos + restBytes - middle);
    if (!lineEnd) return;
    const std::size_t from = std::size_t(static_cast<const char*>(lineEnd) - text.data()) + 1;
    tail.from = Cursor{from, from, 0};
    skipSpaceAt(text, tail.from);
    tail.from.line = 0; // the lines before its first token are the run's own, counted there
    const std::size_t tailBytes = pos + restBytes - std::min(tail.from.pos, pos + restBytes);
    const std::size_t estimate = tailBytes / std::max<std::size_t>(1, runBytes / runNumbers);
    try {
        thread = std::jthread(
            [text, &tail, estimate] { scanRunTail(text, tail, estimate + estimate / 8 + 16); });
    } catch (const std::system_error&) {
    }
}

} // namespace

void Tokenizer::skipSpace() {
    Cursor at{pos_, lineStart_, line_};
    skipSpaceAt(data_, at);
    pos_ = at.pos;
    lineStart_ = at.lineStart;
    line_ = at.line;
}

// Big runs (kParallelRunBytes) are scanned on two threads: this one up to a line start near
// the middle of what is left to the next ']', a second one from there. The second part is
// used only when this scan arrives exactly where the second one began (a ']' or a string in
// between ends the run before it, and then this scan simply goes on); then both scans saw the
// same bytes from the same state, so numbers, lines and columns are those of one thread.
std::size_t Tokenizer::appendNumbers(std::vector<double>& out, std::size_t maxSize) {
    const char* const data = data_.data();
    const char* const dataEnd = data + data_.size();
    std::size_t lastEnd = 0;
    const std::size_t runStart = pos_;
    const std::size_t sizeBefore = out.size();
    Cursor at{pos_, lineStart_, line_};
    RunTail tail;
    std::jthread tailThread; // after `tail`: joined before it goes
    bool splitTried = false;
    std::size_t closeAt = std::string_view::npos;
    for (;;) {
        skipSpaceAt(data_, at);
        if (tailThread.joinable() && at.pos == tail.from.pos) {
            tailThread.join();
            if (tail.ok) {
                out.insert(out.end(), tail.numbers.begin(), tail.numbers.end());
                if (!tail.numbers.empty()) lastEnd = tail.lastEnd;
                at.pos = tail.end.pos;
                at.line += tail.end.line;
                if (tail.end.line > 0) at.lineStart = tail.end.lineStart;
                break;
            }
        }
        if (at.pos >= data_.size()) break;
        double v = 0;
        const char* last = plainNumberAt(data + at.pos, dataEnd, v);
        if (!last) break;
        if (out.size() < maxSize) {
            if (out.size() == out.capacity() && out.size() - sizeBefore >= kBigRun) {
                // The next ']' (the list's end, or a bracket in a comment: then the estimates
                // are short), looked for once per run unless the run passes it.
                if (closeAt == std::string_view::npos || closeAt < at.pos) {
                    const void* close = std::memchr(data + at.pos, ']', data_.size() - at.pos);
                    closeAt =
                        close ? std::size_t(static_cast<const char*>(close) - data) : data_.size();
                }
                const std::size_t restBytes = closeAt - at.pos;
                reserveRestOfRun(out, at.pos - runStart, out.size() - sizeBefore, restBytes);
                if (!splitTried && maxSize == std::numeric_limits<std::size_t>::max()) {
                    splitTried = true;
                    startRunTail(data_, at.pos, restBytes, out.size() - sizeBefore,
                                 at.pos - runStart, tail, tailThread);
                    if (tailThread.joinable()) ++twoThreadRuns_;
                }
            }
            out.push_back(v);
        }
        at.pos = std::size_t(last - data);
        lastEnd = at.pos;
    }
    pos_ = at.pos;
    lineStart_ = at.lineStart;
    line_ = at.line;
    return lastEnd;
}

Token Tokenizer::next() {
    Token t = scan();
    t.end = pos_;
    return t;
}

Token Tokenizer::scan() {
    skipSpace();
    Token t;
    t.line = line_;
    t.column = column();
    t.begin = pos_;
    if (pos_ >= data_.size()) return t;
    const std::size_t start = pos_;
    const auto c = static_cast<unsigned char>(data_[pos_]);
    auto single = [&](TokenKind kind) {
        t.kind = kind;
        t.text = data_.substr(pos_, 1);
        ++pos_;
        return t;
    };
    switch (c) {
    case '{':
        return single(TokenKind::LBrace);
    case '}':
        return single(TokenKind::RBrace);
    case '[':
        return single(TokenKind::LBracket);
    case ']':
        return single(TokenKind::RBracket);
    default:
        break;
    }
    if (version_ == Version::V1) {
        if (c == '(') return single(TokenKind::LParen);
        if (c == ')') return single(TokenKind::RParen);
        if (c == '|') return single(TokenKind::Pipe);
    }
    if (c == '"') {
        ++pos_;
        scratch_.clear();
        bool closed = false;
        while (pos_ < data_.size()) {
            char ch = data_[pos_++];
            if (ch == '"') {
                closed = true;
                break;
            }
            if (ch == '\\' && pos_ < data_.size() && (data_[pos_] == '"' || data_[pos_] == '\\')) {
                scratch_ += data_[pos_++];
                continue;
            }
            if (ch == '\n' || (ch == '\r' && !(pos_ < data_.size() && data_[pos_] == '\n'))) {
                ++line_;
                lineStart_ = pos_;
            }
            scratch_ += ch;
        }
        if (!closed) {
            t.kind = TokenKind::Invalid;
            t.text = "unterminated string";
            return t;
        }
        t.kind = TokenKind::String;
        t.text = scratch_;
        return t;
    }
    const bool signOrDot = c == '+' || c == '-' || c == '.';
    auto at = [&](std::size_t i) -> unsigned char {
        return i < data_.size() ? static_cast<unsigned char>(data_[i]) : 0;
    };
    bool number = isDigit(c);
    if (signOrDot) {
        std::size_t i = pos_ + 1;
        if (c != '.' && at(i) == '.') ++i;
        number = isDigit(at(i));
    }
    if (number) {
        // The token runs to the next separator; then it must be exactly one number.
        std::size_t end = pos_;
        while (end < data_.size()) {
            if (endsNumber(static_cast<unsigned char>(data_[end]))) break;
            ++end;
        }
        t.kind = TokenKind::Number;
        t.text = data_.substr(start, end - start);
        pos_ = end;
        const char* first = data_.data() + start;
        const char* last = data_.data() + end;
        bool negative = false;
        if (*first == '+' || *first == '-') {
            negative = *first == '-';
            ++first;
        }
        if (last - first > 2 && first[0] == '0' && (first[1] == 'x' || first[1] == 'X')) {
            std::uint64_t v = 0;
            const char* p = first + 2;
            for (; p < last; ++p) {
                unsigned char h = static_cast<unsigned char>(*p);
                unsigned d = isDigit(h)               ? h - '0'
                             : (h >= 'a' && h <= 'f') ? h - 'a' + 10
                             : (h >= 'A' && h <= 'F') ? h - 'A' + 10
                                                      : 16;
                if (d == 16 || v > 0xFFFFFFFFull) break;
                v = v * 16 + d;
            }
            t.valid = p == last && v <= 0xFFFFFFFFull;
            t.isInteger = true;
            t.number = negative ? -double(v) : double(v);
            return t;
        }
        double v = 0;
        auto result = fast_float::from_chars(first, last, v);
        t.valid = result.ptr == last &&
                  (result.ec == std::errc() || result.ec == std::errc::result_out_of_range);
        t.isInteger = std::memchr(first, '.', std::size_t(last - first)) == nullptr &&
                      std::memchr(first, 'e', std::size_t(last - first)) == nullptr &&
                      std::memchr(first, 'E', std::size_t(last - first)) == nullptr;
        t.number = negative ? -v : v;
        return t;
    }
    if (c == '.') return single(TokenKind::Period);
    if (isIdFirst(c, version_)) {
        std::size_t end = pos_ + 1;
        while (end < data_.size() && isIdRest(static_cast<unsigned char>(data_[end]), version_))
            ++end;
        t.kind = TokenKind::Identifier;
        t.text = data_.substr(start, end - start);
        pos_ = end;
        return t;
    }
    return single(TokenKind::Invalid);
}

} // namespace facet::vrml
