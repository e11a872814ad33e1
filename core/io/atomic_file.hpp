// Writing a whole file so that a reader sees either the old file or the new one, never half of
// it: the bytes go to a temporary name beside it (a dot file), which is fsync'ed, renamed over
// the file, and the folder fsync'ed. A crash, a kill or a full disk leaves the old file as it was.
#pragma once

#include <filesystem>
#include <span>
#include <string_view>

namespace gustwb::io {

// Throws gustwb::Error naming the file, with `what` ("the checkpoint", "the flow solution") and
// the reason, when the write or the rename fails; the temporary is removed then.
void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes,
                         std::string_view what);
// The same for a file of several pieces, written one after the other (no copy of them joined:
// a checkpoint's sections are the size of the flow).
void writeFileAtomically(const std::filesystem::path& file,
                         std::span<const std::string_view> pieces, std::string_view what);

}  // namespace gustwb::io
