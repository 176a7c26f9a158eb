// What kind of file system entry a mode names, for messages about files that are not regular ones:
// "not a regular file (a FIFO)" when reading, "cannot write P: not a regular file (a folder)" when
// writing. One table, so readers and writers name a kind alike.
#pragma once

#include <sys/stat.h>

namespace scene {

inline const char* fileKind(mode_t mode)
{
    if (S_ISDIR(mode))
        return "a folder";
    if (S_ISCHR(mode))
        return "a character device";
    if (S_ISBLK(mode))
        return "a block device";
    if (S_ISFIFO(mode))
        return "a FIFO";
    if (S_ISSOCK(mode))
        return "a socket";
    return "an unknown kind of file";
}

} // namespace scene
