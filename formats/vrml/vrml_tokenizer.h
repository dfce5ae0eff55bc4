// formats/vrml/vrml_tokenizer.h: the lexical layer shared by VRML 1.0 and VRML97 (and Inventor 2.1
// ascii, read as VRML 1.0).
//
// Contract
// - Streams: next() scans one token from the current position; nothing is buffered for the
//   whole file. Token text is a view into the input (strings with escapes are unescaped into
//   the token's own storage), valid until the next call to next().
// - White space: spaces, tabs, CR, LF, commas (ISO/IEC 14772-1 5.1.2; form feed and vertical
//   tab too) and # comments to the end of the line. Lines end at LF, CRLF or a lone CR; columns are
//   1-based bytes.
// - Numbers: anything starting with a digit, or with + - . followed by a digit (or '.' digit):
//   1, -1.5, .5, 1e-3, 1.E+2, +3, and hex integers 0x1F (SFInt32, SFImage). Parsed with
//   fast_float into a double (every int32 is exact). A malformed number is a token of kind
//   Number with `valid` false; the parser reports it.
// - Identifiers follow the VRML97 grammar (5.1.2 IdFirstChar / IdRestChars: no control
//   characters, space, " # ' , . [ \ ] { }; no digit, + or - first). In VRML 1.0 mode ( | ) are
//   punctuation too (SFBitMask "(SIDES | TOP)"); in VRML97 they are identifier characters.
// - Strings: "..." with \" and \\ escapes (a backslash before anything else is kept), may span
//   lines.
// - Thread-safety: a tokenizer is one object over one input; distinct ones are independent.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace facet::vrml {

enum class TokenKind {
    End,
    Identifier,
    Number,
    String,
    LBrace,
    RBrace,
    LBracket,
    RBracket,
    LParen,  // VRML 1.0 only
    RParen,  // VRML 1.0 only
    Pipe,    // VRML 1.0 only
    Period,  // ROUTE a.b
    Invalid, // a byte no token starts with
};

struct Token {
    TokenKind kind = TokenKind::End;
    std::string_view text;  // raw text (String: unescaped contents, without quotes)
    double number = 0;      // Number only
    bool valid = true;      // Number: parsed completely
    bool isInteger = false; // Number: no '.', no exponent (or hex)
    std::uint32_t line = 1, column = 1;
    // Byte offsets into the tokenizer's data: first byte (a string's opening quote) and one past
    // the last (its closing quote). For measuring which bytes of a file a reader uses.
    std::size_t begin = 0, end = 0;
};

// "'text'" or "end of file" etc., for "expected X, got Y" messages.
std::string describe(const Token& token);

enum class Version { V1, V2 };

// Which header the data starts with ("#VRML V1.0 ascii", "#VRML V2.0 utf8", "#Inventor V2.1
// ascii"); false when it is none of ours (a BOM must be removed first).
struct Header {
    Version version;
    std::string_view text; // e.g. "#VRML V2.0 utf8"
};
bool parseHeader(std::string_view data, Header& header);

class Tokenizer {
public:
    Tokenizer(std::string_view data, Version version);
    Token next();
    // Fast path for runs of numbers (MFFloat, MFVec3f, MFInt32 ...): appends the numbers that
    // follow to `out` for as long as next() would return valid decimal Number tokens (hex ones
    // and anything else stop the run, unconsumed), without making tokens. Returns the end
    // offset of the last number appended, 0 when none was. Lines and columns stay counted.
    // Once `out` holds maxSize numbers the run is still read (and ends) the same way, but
    // nothing more is stored.
    std::size_t appendNumbers(std::vector<double>& out,
                              std::size_t maxSize = std::numeric_limits<std::size_t>::max());
    std::uint32_t line() const { return line_; }
    // Runs appendNumbers() scanned on two threads so far (their second part used or not).
    std::size_t twoThreadRuns() const { return twoThreadRuns_; }
    std::uint32_t column() const { return std::uint32_t(pos_ - lineStart_ + 1); }

private:
    Token scan();
    void skipSpace();
    std::string_view data_;
    std::size_t pos_ = 0;
    std::size_t lineStart_ = 0;
    std::uint32_t line_ = 1;
    Version version_;
    std::string scratch_; // unescaped string contents
    std::size_t twoThreadRuns_ = 0;
};

} // namespace facet::vrml
