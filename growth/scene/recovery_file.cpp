#include "recovery_file.h"

#include "json_reader.h"
#include "json_write.h"
#include "load_failure.h"

#include <cinttypes>
#include <cstdio>
#include <ctime>

namespace scene {

namespace {

using detail::Json;

constexpr int kRecoveryVersion = 1;

bool readHex64(detail::Reader& r, const Json& j, const std::string& ptr, uint64_t& out)
{
    std::string s;
    if (!r.string(j, ptr, s))
        return false;
    bool hex = s.size() == 16 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
    if (!hex) {
        r.error(ptr, "expected 16 lower-case hex digits, got \"" + s + "\"");
        return false;
    }
    out = std::stoull(s, nullptr, 16);
    return true;
}

// The header: everything but the script.
void readHeader(detail::Reader& r, const Json& root, RecoveryFile& out)
{
    r.field(root, "", "format", true, [&](const Json& v, const std::string& p) {
        std::string f;
        if (r.string(v, p, f) && f != "sylva-recovery")
            r.error(p, "expected \"sylva-recovery\", got \"" + f + "\"");
        return true;
    });
    r.field(root, "", "version", true, [&](const Json& v, const std::string& p) {
        int64_t version = 0;
        if (r.integer(v, p, INT64_MIN, INT64_MAX, version) && version != kRecoveryVersion)
            r.error(p, "unsupported version " + std::to_string(version) + " (this Sylva reads " +
                           std::to_string(kRecoveryVersion) + ")");
        return true;
    });
    using P = const std::string&;
    r.field(root, "", "scene", true, [&](const Json& v, P p) { return r.string(v, p, out.scene); });
    r.field(root, "", "sceneBytes", true, [&](const Json& v, P p) { return r.u64(v, p, out.sceneBytes); });
    r.field(root, "", "sceneHash", true, [&](const Json& v, P p) { return readHex64(r, v, p, out.sceneHash); });
    r.field(root, "", "written", true, [&](const Json& v, P p) { return r.string(v, p, out.written); });
    r.field(root, "", "edits", true, [&](const Json& v, P p) { return r.u64(v, p, out.edits); });
}

// The script is an ordinary sylva-script: parsed by the script reader, its pointers under /script.
void readScript(const Json& root, const std::string& fileName, const Scene& context, std::vector<LoadError>& errors,
                RecoveryFile& out)
{
    auto it = root.find("script");
    if (it == root.end()) {
        errors.push_back({fileName, "/script", "required"});
        return;
    }
    ScriptLoadResult script = parseScript(it->dump(), fileName, context);
    for (LoadError& e : script.errors) {
        e.pointer = "/script" + e.pointer;
        errors.push_back(std::move(e));
    }
    if (script.script)
        out.script = std::move(*script.script);
}

} // namespace

uint64_t contentHash(std::string_view bytes)
{
    uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 0x100000001b3ull;
    }
    return h;
}

std::optional<FileStamp> stampFile(const std::filesystem::path& path)
{
    InputRead read = readInput(path, InputKind::Scene);
    if (!read.bytes)
        return std::nullopt;
    return FileStamp{read.bytes->size(), contentHash(*read.bytes)};
}

RecoveryLoadResult parseRecovery(std::string_view text, const std::string& fileName, const Scene& context)
{
    RecoveryLoadResult result;
    try {
        detail::StrictParse parsed = detail::parseStrict(text, fileName);
        result.errors = std::move(parsed.errors);
        if (!parsed.root)
            return result;
        detail::Reader r(fileName, result.errors);
        RecoveryFile recovery;
        if (r.object(*parsed.root, "",
                     {"format", "version", "scene", "sceneBytes", "sceneHash", "written", "edits", "script"})) {
            readHeader(r, *parsed.root, recovery);
            readScript(*parsed.root, fileName, context, result.errors, recovery);
        }
        if (result.errors.empty())
            result.recovery = std::move(recovery);
    } catch (const std::exception& e) {
        result.recovery.reset();
        detail::addLoadFailure(result.errors, fileName, e);
    }
    return result;
}

RecoveryLoadResult loadRecovery(const std::filesystem::path& path, const Scene& context)
{
    return detail::parseFile<RecoveryLoadResult>(path, InputKind::Script, [&](std::string_view text, const std::string& fileName) {
        return parseRecovery(text, fileName, context);
    });
}

// The header is written by hand around the script's own text, so the script is not serialized twice.
std::string serializeRecovery(const RecoveryFile& recovery)
{
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016" PRIx64, recovery.sceneHash);
    auto quoted = [](const std::string& s) {
        return detail::OrderedJson(s).dump(-1, ' ', false, detail::OrderedJson::error_handler_t::replace);
    };
    std::string out = "{\"format\": \"sylva-recovery\", \"version\": " + std::to_string(kRecoveryVersion) + ",\n";
    out += " \"scene\": " + quoted(recovery.scene) + ",\n";
    out += " \"sceneBytes\": " + std::to_string(recovery.sceneBytes) + ", \"sceneHash\": \"" + hash + "\",\n";
    out += " \"written\": " + quoted(recovery.written) + ", \"edits\": " + std::to_string(recovery.edits) + ",\n";
    out += " \"script\": " + serializeScript(recovery.script) + "}\n";
    return out;
}

std::string utcNow()
{
    std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &utc);
    return text;
}

} // namespace scene
