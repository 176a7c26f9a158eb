// What an exception escaping a loader becomes: one error about the whole file, worded in one place.
// Running out of memory or past a container's size limit is the file's doing (it is too large); any
// other exception is ours. TooManyErrors is no failure: the errors so far are the result.
#pragma once

#include "load_error.h"

#include <new>
#include <stdexcept>

namespace scene::detail {

inline void addLoadFailure(std::vector<LoadError>& errors, const std::string& fileName, const std::exception& e)
{
    if (dynamic_cast<const TooManyErrors*>(&e))
        return;
    if (dynamic_cast<const std::bad_alloc*>(&e))
        errors.push_back({fileName, "", "out of memory while loading"});
    else if (dynamic_cast<const std::length_error*>(&e))
        errors.push_back({fileName, "", std::string("too large to load: ") + e.what()});
    else
        errors.push_back({fileName, "", std::string("internal error while loading: ") + e.what()});
}

} // namespace scene::detail
