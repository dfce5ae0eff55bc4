#include "frontends/viewer/recent_files.h"

#include "formats/io/atomic_file.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <system_error>

namespace facet {

std::string recentFilesPath() {
    const char* state = std::getenv("XDG_STATE_HOME");
    if (state && *state) return std::string(state) + "/facet/recent-files";
    const char* home = std::getenv("HOME");
    if (home && *home) return std::string(home) + "/.local/state/facet/recent-files";
    return {};
}

std::vector<std::string> readRecentFiles(const std::string& file) {
    std::vector<std::string> recent;
    if (file.empty()) return recent;
    std::ifstream in(file);
    std::string line;
    while (recent.size() < kMaxRecentFiles && std::getline(in, line))
        if (!line.empty()) recent.push_back(line);
    return recent;
}

void addRecentFile(std::vector<std::string>& recent, const std::string& path) {
    std::error_code ec;
    std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    const std::string entry = (ec ? std::filesystem::path(path) : absolute).lexically_normal();
    recent.erase(std::remove(recent.begin(), recent.end(), entry), recent.end());
    recent.insert(recent.begin(), entry);
    if (recent.size() > kMaxRecentFiles) recent.resize(kMaxRecentFiles);
}

bool writeRecentFiles(const std::string& file, const std::vector<std::string>& recent,
                      std::string& error) {
    if (file.empty()) return true;
    const std::filesystem::path target(file);
    std::error_code ec;
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) {
        error = target.parent_path().string() + ": " + ec.message();
        return false;
    }
    std::string text;
    for (const std::string& path : recent) text += path + '\n';
    try {
        writeFileAtomically(file, std::as_bytes(std::span(text.data(), text.size())));
    } catch (const std::exception& e) {
        error = e.what();
        return false;
    }
    return true;
}

} // namespace facet
