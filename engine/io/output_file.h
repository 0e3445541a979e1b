// The one way glint writes an output file: checked target, temporary file beside it, rename.
//
// Contract, the same for every command and every writer (images, reports, CSV, SVG, the pipeline
// cache):
// - Only a regular file or a new path is replaced. A device (/dev/full), a FIFO, a socket, a
//   directory, or a symbolic link whose target lies outside the output's folder is refused with an
//   input Error (CLI exit 2) that names the path and what it is. A symbolic link that stays inside
//   the folder is followed: the file it points at is replaced, the link is kept.
// - The bytes go to `<name>.tmp-<pid>-<n>` in the same folder, which is renamed over the target
//   only after every byte is written and closed. Readers see the old file or the whole new one,
//   never a part; concurrent writers to one path leave one of their complete files; a SIGKILL at
//   any moment leaves no partial file under the output name.
// - The temporary is removed on every error path, and on SIGTERM, SIGINT, SIGHUP and SIGXFSZ
//   (e.g. `ulimit -f`): while a write is in flight, handlers for those signals (installed once,
//   only where the disposition is still the default) unlink it, restore the default and re-raise.
//   SIGKILL cannot be caught: it may leave a `.tmp-` file, never a partial output.
#pragma once

#include <glint/result.h>

#include <filesystem>

namespace glint {

// Whether `path` may be replaced by write_file_atomic; the file it would actually replace (the
// link's target for an inside-the-folder symbolic link, else `path`) or the reason it may not.
Result<std::filesystem::path> check_output_target(const std::filesystem::path& path);

// Writes bytes to `path` under the contract above. Errors name the file: input errors for a
// target that may not be replaced, runtime errors for failures of the OS (disk full, EFBIG).
Status write_file_atomic(const std::filesystem::path& path, const void* data, size_t size);

} // namespace glint
