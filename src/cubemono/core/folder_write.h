#pragma once
/// \file folder_write.h
/// Writing several files so that a reader, a crash or a second writer never sees a mixture: the
/// output folder is switched from its old content to the new in one atomic step, the exchange of
/// two directory names (Linux renameat2 RENAME_EXCHANGE).
///
/// How: the new content is built in full in a staging folder beside the output folder
/// (`.<name>.cubemono-<pid>` in the same parent, so on the same file system): the new files,
/// written and fsync'ed, and hard links to every entry of the old folder that this write does not
/// replace (so that files other commands wrote there stay, byte for byte and inode for inode).
/// Then the two names are exchanged; the staging name now holds the old content, which is removed.
/// A missing output folder is created by renaming the staging folder to its name.
///
/// What this guarantees: at every instant the output folder's name shows either the old content
/// or the new, whole. A process killed before the exchange leaves the old content and its
/// unfinished staging folder; killed after, the new content and the old one under the staging
/// name. Either leftover is a hidden `.<name>.cubemono-*` folder beside the output, removed by the
/// next write into that folder. A failure (a full disk, a name in the way) removes the staging
/// folder and the parent folders this write created, and leaves the output folder untouched.
///
/// Concurrency: every write holds an exclusive flock(2) on the parent folder from before its
/// staging folder is made until its leftovers are gone; a second writer into the same parent
/// waits (and says so through `progress`), then works on the content the first one left. Writers
/// that are not cubemono are not locked out; their changes to the old folder during the write are
/// kept only if they were made to files that already existed (the hard links share the inode).
///
/// Refused (WriteError): an output folder that is the current directory or holds it (the exchange
/// would leave the shell in a removed folder), the root, a folder that holds a special file (a
/// device, socket or pipe cannot be carried over), and a file name that a folder is in the way of
/// (or the reverse).
///
/// Fault injection, for the tests of all this: $CUBEMONO_FAULT_STEP=N stops the process with
/// SIGKILL just before the N-th step of the writes of this process (each file written, each entry
/// carried over, the exchange, the removal of the old content, and one step after the last), and
/// $CUBEMONO_FAULT_STEP=N:fail makes that step fail instead (steps before the exchange only);
/// $CUBEMONO_FAULT_DELAY_MS=T waits T ms before every step (so that concurrent writers overlap).
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cubemono {

/// A write that could not be made; the output folder is as it was. The command line answers it
/// as bad input (exit 2).
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// (name, content) pairs; a name may hold subfolders ("lowest_landau_level/M_00.json").
using FileContents = std::vector<std::pair<std::string, std::string>>;

/// Optional messages for a human (a wait for another writer); never required.
using WriteProgress = std::function<void(const std::string&)>;

/// Writes every file of `files` into the folder `dir` (created if missing) all or nothing; the
/// folder's other entries stay as they are.
/// \throws WriteError as described above; nothing is changed then.
void write_into_folder(const std::string& dir, const FileContents& files, const WriteProgress& progress = {});

/// Replaces the folder `dir` as a whole by what `fill(staging)` writes into the empty folder
/// `staging` (a figure's folder: the data, then the drawings made from them). If `fill` throws, the
/// exception is passed on and `dir` is untouched.
void replace_folder(const std::string& dir, const std::function<void(const std::string& staging)>& fill,
                    const WriteProgress& progress = {});

/// Writes every file of `files` as a new file under the existing folder `folder` (subfolders
/// made as needed), each flushed to the disk: what a `fill` callback uses. Each file is one step of
/// the fault injection.
/// \throws WriteError naming the file.
void write_new_files(const std::string& folder, const FileContents& files);

}  // namespace cubemono
