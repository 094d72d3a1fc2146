#pragma once
/// \file eigenvalue_file.h
/// The eigenvalue lists that `cubemono oracle --eigenvalues` reads: numbers separated by blanks,
/// commas or newlines, '#' starting a comment to the end of its line, in a regular file of at most
/// 64 MiB; or a NumPy float64 vector (a name ending in .npy, at most 4 GiB; io/npy.h).
/// Strict: a word that is not a finite number (an embedded NUL included; a subnormal such as
/// 4.9e-324 is a number), a word over 256 characters, or a list with no number is an
/// std::invalid_argument naming the file, the line and the word. The text is streamed twice and
/// never held: memory is 8 bytes per number.
#include <string>
#include <vector>

namespace cubemono {

std::vector<double> read_eigenvalues(const std::string& path);

}  // namespace cubemono
