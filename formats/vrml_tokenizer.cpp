#include "formats/vrml_tokenizer.h"

#include <fast_float/fast_float.h>

#include <cstring>

namespace facet::vrml {

namespace {

bool isDigit(unsigned char c) { return c >= '0' && c <= '9'; }

// ISO/IEC 14772-1 5.1.2: IdRestChars exclude 0x0-0x20, 0x22 " 0x23 # 0x27 ' 0x2c , 0x2e .
// 0x5b [ 0x5c \ 0x5d ] 0x7b { 0x7d } 0x7f.
bool isIdRest(unsigned char c, Version v) {
    if (c <= 0x20 || c == 0x7f) return false;
    switch (c) {
    case '"': case '#': case '\'': case ',': case '.': case '[': case '\\': case ']': case '{':
    case '}':
        return false;
    case '(': case ')': case '|':
        return v == Version::V2;
    default:
        return true;
    }
}

// IdFirstChar additionally excludes digits, + and -.
bool isIdFirst(unsigned char c, Version v) {
    return isIdRest(c, v) && !isDigit(c) && c != '+' && c != '-';
}

} // namespace

std::string describe(const Token& token) {
    switch (token.kind) {
    case TokenKind::End: return "end of file";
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
    if (line.starts_with("#VRML V1.0 ascii")) header = {Version::V1, line};
    else if (line.starts_with("#VRML V2.0 utf8")) header = {Version::V2, line};
    else if (line.starts_with("#Inventor V2.1 ascii")) header = {Version::V1, line};
    else return false;
    return true;
}

Tokenizer::Tokenizer(std::string_view data, Version version) : data_(data), version_(version) {}

void Tokenizer::skipSpace() {
    while (pos_ < data_.size()) {
        char c = data_[pos_];
        if (c == '\n' || c == '\r') {
            ++pos_;
            if (c == '\r' && pos_ < data_.size() && data_[pos_] == '\n') ++pos_;
            ++line_;
            lineStart_ = pos_;
        } else if (c == ' ' || c == '\t' || c == ',' || c == '\f' || c == '\v') {
            ++pos_;
        } else if (c == '#') {
            while (pos_ < data_.size() && data_[pos_] != '\n' && data_[pos_] != '\r') ++pos_;
        } else {
            break;
        }
    }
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
    case '{': return single(TokenKind::LBrace);
    case '}': return single(TokenKind::RBrace);
    case '[': return single(TokenKind::LBracket);
    case ']': return single(TokenKind::RBracket);
    default: break;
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
            auto ch = static_cast<unsigned char>(data_[end]);
            if (ch <= 0x20 || ch == ',' || ch == '#' || ch == '[' || ch == ']' || ch == '{' ||
                ch == '}' || ch == '"' || ch == ')' || ch == '|' || ch == '(')
                break;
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
        t.valid = result.ptr == last && (result.ec == std::errc() ||
                                         result.ec == std::errc::result_out_of_range);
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
