#include "formats/vrml/vrml_url.h"

#include "formats/io/ascii_case.h"

#include <cctype>
#include <filesystem>
#include <system_error>

namespace facet::vrml {

namespace {

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string percentDecoded(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size()) {
            int hi = hexValue(s[i + 1]), lo = hexValue(s[i + 2]);
            if (hi >= 0 && lo >= 0) {
                out += char(hi * 16 + lo);
                i += 2;
                continue;
            }
        }
        out += s[i];
    }
    return out;
}

// Length of a URL scheme ("http" in "http://...") at the start of s, 0 when there is none.
// RFC 2396 3.1: alpha *( alpha | digit | "+" | "-" | "." ) ":"; one letter is a DOS drive.
std::size_t schemeLength(const std::string& s) {
    std::size_t i = 0;
    while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '+' ||
                            s[i] == '-' || s[i] == '.'))
        ++i;
    if (i < 2 || i >= s.size() || s[i] != ':' || !std::isalpha(static_cast<unsigned char>(s[0])))
        return 0;
    return i;
}

} // namespace

LocalUrlPath localUrlPath(const std::string& url, const std::string& baseDirectory) {
    std::string path = url;
    if (auto hash = path.find('#'); hash != std::string::npos) path.erase(hash);
    if (std::size_t scheme = schemeLength(path); scheme > 0) {
        const std::string name = asciiLowercase(path.substr(0, scheme));
        if (name != "file") return {"", "not fetched: Facet reads local files only"};
        path = percentDecoded(path.substr(scheme + 1));
        if (path.starts_with("//localhost/"))
            path.erase(0, 11);
        else if (path.starts_with("///"))
            path.erase(0, 2);
        else if (path.starts_with("//"))
            return {"", "not fetched: a file on another host"};
    }
    for (char& c : path)
        if (c == '\\') c = '/';
    if (path.empty()) return {"", "empty url"};
    std::filesystem::path p(path);
    if (!p.is_absolute()) p = std::filesystem::path(baseDirectory) / p;
    return {p.string(), ""};
}

FileBytes readUrlFile(const std::string& path, std::uint64_t maxBytes) {
    return readWholeFile(path, {.regularOnly = true, .maxBytes = maxBytes});
}

std::string canonicalPath(const std::string& path) {
    std::error_code ec;
    std::string canonical = std::filesystem::weakly_canonical(path, ec).string();
    return ec ? path : canonical;
}

} // namespace facet::vrml
