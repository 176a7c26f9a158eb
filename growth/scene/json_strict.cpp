#include "json_strict.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <iterator>
#include <new>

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

// The parser's tally of the memory its values take (kMaxDomBytes): measured on libstdc++, a number in
// an array takes 32 bytes (its slot and the array's spare capacity), an empty object 97, an empty
// string 79, an empty array 66, an object key with a number 120.
constexpr size_t kValueBytes = 32;
constexpr size_t kNodeBytes = 64; // a string, array or object: its heap part
constexpr size_t kKeyBytes = 96;  // an object member: its map node and key

class DomBuilder {
public:
    DomBuilder(const std::string& fileName, std::vector<LoadError>& errors) : file_(fileName), errors_(errors) {}
    ~DomBuilder()
    {
        releaseDom(root_);
        for (Json& j : discarded_)
            releaseDom(j);
    }
    DomBuilder(const DomBuilder&) = delete;
    DomBuilder& operator=(const DomBuilder&) = delete;

    Json& root() { return root_; }

    bool null() { return put(Json(nullptr), 0); }
    bool boolean(bool b) { return put(Json(b), 0); }
    // Only a literal with a minus sign comes here: "-0" is stored as the 0 it equals, so every field
    // reads it as 0 (an unsigned field would otherwise see a signed zero and refuse it).
    bool number_integer(Json::number_integer_t v)
    {
        return put(v == 0 ? Json(Json::number_unsigned_t(0)) : Json(v), 0);
    }
    bool number_unsigned(Json::number_unsigned_t v) { return put(Json(v), 0); }
    bool number_float(Json::number_float_t v, const std::string& literal)
    {
        if (!std::isfinite(v)) {
            error(pointer(), "number " + literal + " is out of range");
            return false;
        }
        return put(Json(v), 0);
    }
    bool string(std::string& s)
    {
        const size_t bytes = kNodeBytes + s.size();
        return put(Json(std::move(s)), bytes);
    }
    bool binary(Json::binary_t& b)
    {
        const size_t bytes = kNodeBytes + b.size();
        return put(Json::binary(std::move(b)), bytes);
    }

    bool start_object(size_t) { return open(Json::object()); }
    bool end_object() { return close(); }
    bool start_array(size_t) { return open(Json::array()); }
    bool end_array() { return close(); }

    bool key(std::string& k)
    {
        if (!charge(kKeyBytes + k.size()))
            return false;
        Frame& f = stack_.back();
        f.key = std::move(k);
        f.pending = true;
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
        std::string key;        // objects: the last key read
        bool pending = false;   // objects: that key's value is not complete yet
        bool duplicate = false; // objects: that key was seen before
    };

    void error(std::string ptr, std::string reason) { addError(errors_, {file_, std::move(ptr), std::move(reason)}); }

    // The pointer of the value being read: the open containers, then the pending key or the next
    // index. Between an object's members (after a value, before the next key) it is the object's own.
    std::string pointer() const
    {
        std::string p;
        for (size_t i = 0; i < stack_.size(); ++i) {
            const Frame& f = stack_[i];
            const bool inner = i + 1 < stack_.size(); // its open child is already in the container
            if (f.node->is_object()) {
                if (inner || f.pending)
                    p += '/' + escapePointer(f.key);
            } else {
                p += '/' + std::to_string(inner ? f.node->size() - 1 : f.node->size());
            }
        }
        return p;
    }

    // Adds `bytes` to the tally; false (after reporting, once) when the values would take too much.
    bool charge(size_t bytes)
    {
        used_ += bytes;
        if (used_ <= kMaxDomBytes)
            return true;
        if (!syntaxError_)
            error("", "too large to load: its " + std::to_string(values_) + " JSON values so far would take more than " +
                          std::to_string(kMaxDomBytes >> 20) + " MiB of memory");
        syntaxError_ = true;
        return false;
    }

    Json* place(Json&& v)
    {
        ++values_;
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

    // The value just placed is complete: its object waits for the next key.
    void completed()
    {
        if (!stack_.empty() && stack_.back().node->is_object())
            stack_.back().pending = false;
    }

    bool put(Json&& v, size_t heapBytes)
    {
        if (!charge(kValueBytes + heapBytes))
            return false;
        place(std::move(v));
        completed();
        return true;
    }

    bool open(Json&& container)
    {
        if (stack_.size() >= kMaxDepth) {
            error(pointer(), "nested deeper than " + std::to_string(kMaxDepth) + " levels");
            syntaxError_ = true;
            return false;
        }
        if (!charge(kValueBytes + kNodeBytes))
            return false;
        Json* node = place(std::move(container));
        stack_.push_back({node, {}, false, false});
        return true;
    }

    bool close()
    {
        stack_.pop_back();
        completed();
        return true;
    }

    const std::string& file_;
    std::vector<LoadError>& errors_;
    Json root_;
    std::vector<Frame> stack_;
    std::deque<Json> discarded_; // values of duplicate keys: parsed, then dropped (stable addresses)
    size_t used_ = 0;            // the tally of the values' memory
    size_t values_ = 0;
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

StrictParse::~StrictParse()
{
    if (root)
        releaseDom(*root);
}

void releaseDom(Json& j) noexcept
{
    // A container is popped from its parent only once it is empty, so no destructor sees children.
    std::array<Json*, kMaxDepth + 2> stack{};
    size_t n = 0;
    stack[n++] = &j;
    auto full = [](const Json& x) { return x.is_structured() && !x.empty(); };
    while (n > 0) {
        Json& top = *stack[n - 1];
        if (top.is_array() && !top.empty()) {
            auto& a = top.get_ref<Json::array_t&>();
            if (full(a.back()) && n < stack.size())
                stack[n++] = &a.back();
            else
                a.pop_back();
        } else if (top.is_object() && !top.empty()) {
            auto& o = top.get_ref<Json::object_t&>();
            auto last = std::prev(o.end());
            if (full(last->second) && n < stack.size())
                stack[n++] = &last->second;
            else
                o.erase(last);
        } else {
            --n;
        }
    }
}

StrictParse parseStrict(std::string_view text, const std::string& fileName)
{
    StrictParse result;
    if (text.empty()) {
        result.errors.push_back({fileName, "", "empty file (expected a JSON object)"});
        return result;
    }
    bool ok = false;
    try {
        DomBuilder builder(fileName, result.errors);
        ok = Json::sax_parse(text.data(), text.data() + text.size(), &builder);
        if (ok && !builder.failed())
            result.root = std::move(builder.root());
    } catch (const TooManyErrors&) { // duplicate keys: the errors so far are the result
        result.root.reset();
        return result;
    } catch (const std::bad_alloc&) {
        result.root.reset();
        result.errors.push_back({fileName, "", "out of memory while parsing " + std::to_string(text.size()) + " bytes"});
        return result;
    } catch (const std::exception& e) {
        result.root.reset();
        result.errors.push_back({fileName, "", std::string("cannot parse: ") + e.what()});
        return result;
    }
    if (!result.root && result.errors.empty())
        result.errors.push_back({fileName, "", "invalid JSON"});
    return result;
}

} // namespace scene::detail
