#include "json_strict.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace scene::detail {
namespace {

// nlohmann quotes the offending input, which may be binary: keep error lines printable ASCII.
std::string printable(const std::string& s)
{
    std::string out;
    for (char c : s) {
        auto u = uint8_t(c);
        if (u < 0x20 || u >= 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", unsigned(u));
            out += buf;
        } else {
            out += c;
        }
    }
    return out;
}

class DomBuilder {
public:
    DomBuilder(const std::string& fileName, std::vector<LoadError>& errors) : file_(fileName), errors_(errors) {}

    Json& root() { return root_; }

    bool null() { return put(Json(nullptr)); }
    bool boolean(bool b) { return put(Json(b)); }
    bool number_integer(Json::number_integer_t v) { return put(Json(v)); }
    bool number_unsigned(Json::number_unsigned_t v) { return put(Json(v)); }
    bool number_float(Json::number_float_t v, const std::string& literal)
    {
        if (!std::isfinite(v)) {
            error(pointer(), "number " + literal + " is out of range");
            return false;
        }
        return put(Json(v));
    }
    bool string(std::string& s) { return put(Json(std::move(s))); }
    bool binary(Json::binary_t& b) { return put(Json::binary(std::move(b))); }

    bool start_object(size_t) { return open(Json::object()); }
    bool end_object() { return close(); }
    bool start_array(size_t) { return open(Json::array()); }
    bool end_array() { return close(); }

    bool key(std::string& k)
    {
        Frame& f = stack_.back();
        f.key = std::move(k);
        f.duplicate = f.node->contains(f.key);
        if (f.duplicate)
            error(pointer(), "duplicate key \"" + f.key + "\" (the first one counts)");
        return true;
    }

    bool parse_error(size_t position, const std::string&, const nlohmann::detail::exception& ex)
    {
        std::string message = ex.what();
        if (auto bracket = message.find("] "); message.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos)
            message.erase(0, bracket + 2);
        constexpr std::string_view kAt = "parse error at ";
        std::string reason = "invalid JSON at byte " + std::to_string(position);
        if (message.rfind(kAt, 0) == 0)
            reason += ", " + message.substr(kAt.size());
        else
            reason += ": " + message;
        error(pointer(), printable(reason));
        syntaxError_ = true;
        return false;
    }

    bool failed() const { return syntaxError_; }

private:
    struct Frame {
        Json* node;
        std::string key;        // objects: the key whose value comes next
        bool duplicate = false; // objects: that key was seen before
    };

    void error(std::string ptr, std::string reason)
    {
        errors_.push_back({file_, std::move(ptr), std::move(reason)});
    }

    // The pointer of the value being read: the open containers, then the next key or index.
    std::string pointer() const
    {
        std::string p;
        for (size_t i = 0; i < stack_.size(); ++i) {
            const Frame& f = stack_[i];
            const bool inner = i + 1 < stack_.size(); // its open child is already in the container
            p += '/';
            if (f.node->is_object())
                p += escapePointer(f.key);
            else
                p += std::to_string(inner ? f.node->size() - 1 : f.node->size());
        }
        return p;
    }

    Json* place(Json&& v)
    {
        if (stack_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& f = stack_.back();
        if (f.node->is_array()) {
            f.node->push_back(std::move(v));
            return &f.node->back();
        }
        if (f.duplicate) {
            discarded_.push_back(std::move(v));
            return &discarded_.back();
        }
        auto& object = f.node->get_ref<Json::object_t&>();
        return &object.emplace(f.key, std::move(v)).first->second;
    }

    bool put(Json&& v)
    {
        place(std::move(v));
        return true;
    }

    bool open(Json&& container)
    {
        if (stack_.size() >= kMaxDepth) {
            error(pointer(), "nested deeper than " + std::to_string(kMaxDepth) + " levels");
            syntaxError_ = true;
            return false;
        }
        Json* node = place(std::move(container));
        stack_.push_back({node, {}, false});
        return true;
    }

    bool close()
    {
        stack_.pop_back();
        return true;
    }

    const std::string& file_;
    std::vector<LoadError>& errors_;
    Json root_;
    std::vector<Frame> stack_;
    std::deque<Json> discarded_; // values of duplicate keys: parsed, then dropped (stable addresses)
    bool syntaxError_ = false;
};

} // namespace

std::string escapePointer(std::string_view token)
{
    std::string s;
    s.reserve(token.size());
    for (char c : token) {
        if (c == '~')
            s += "~0";
        else if (c == '/')
            s += "~1";
        else
            s += c;
    }
    return s;
}

StrictParse parseStrict(std::string_view text, const std::string& fileName)
{
    StrictParse result;
    if (text.empty()) {
        result.errors.push_back({fileName, "", "empty file (expected a JSON object)"});
        return result;
    }
    DomBuilder builder(fileName, result.errors);
    bool ok = false;
    try {
        ok = Json::sax_parse(text.data(), text.data() + text.size(), &builder);
    } catch (const std::exception& e) {
        result.errors.push_back({fileName, "", std::string("cannot parse: ") + e.what()});
        return result;
    }
    if (!ok || builder.failed()) {
        if (result.errors.empty())
            result.errors.push_back({fileName, "", "invalid JSON"});
        return result;
    }
    result.root = std::move(builder.root());
    return result;
}

std::optional<std::string> readFile(const std::string& path, std::string& error)
{
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = std::string("cannot open: ") + std::strerror(errno);
        return std::nullopt;
    }
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        ::close(fd);
        error = std::string("cannot open: ") + std::strerror(EISDIR);
        return std::nullopt;
    }
    std::string text;
    char buffer[1 << 16];
    for (;;) {
        ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            error = std::string("cannot read: ") + std::strerror(errno);
            ::close(fd);
            return std::nullopt;
        }
        if (n == 0)
            break;
        text.append(buffer, size_t(n));
    }
    ::close(fd);
    return text;
}

} // namespace scene::detail
