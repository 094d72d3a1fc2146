#pragma once
/// \file certificate_file.h
/// A certificate file as `cubemono check-certificate` reads it: a regular file of at most 8 MiB
/// (io/bounded_file.h), JSON with no key twice in one object, nested at most 32 deep, and well
/// formed for its kind (validate_certificate, certify/check_certificate.h: fields, types, lengths,
/// ranges, indices). Whether its claims hold is check_certificate's question; this answers only
/// whether there is a certificate to ask it of.
///
/// The file is read as a stream of JSON events, never as one document tree (which takes up to 14
/// times the text): the first reading keeps its skeleton, everything but the entries of its one
/// long array (CertificateSource), and every later reading hands those entries over one at a time.
/// What is held at once is the skeleton (at most kMaxSkeletonValues values) and one entry (at most
/// kMaxEntryValues), in arrays of at most kMaxArrayValues (the streamed ones apart), with strings
/// no longer than the file; no valid certificate needs more (the largest lattice entry the schema
/// allows holds about 1.7 10^5 values, its longest array 3072). A tree takes at most about 30
/// bytes per value and every value at least 2 bytes of text, so what is held stays within twice
/// the file plus 8 MiB (measured in tests/tools/test_cli.cpp).
#include <cstddef>
#include <memory>
#include <string>

#include "cubemono/certify/check_certificate.h"

namespace cubemono {

constexpr std::size_t kMaxSkeletonValues = std::size_t{1} << 16;
constexpr std::size_t kMaxEntryValues = std::size_t{1} << 18;
constexpr std::size_t kMaxArrayValues = 4096;
constexpr std::size_t kMaxCertificateDepth = 32;

/// An open certificate file, validated: its skeleton in memory, its streamed entries read again
/// from the same open file each time they are visited (a file changed in between is then
/// reported by check_certificate as malformed, never checked unvalidated).
class CertificateFile final : public CertificateSource {
 public:
  /// Reads and validates the file at `path`.
  /// \throws std::invalid_argument naming the file and, for a malformed certificate, the JSON
  ///         pointer of the first bad value and what was expected there.
  explicit CertificateFile(const std::string& path);
  ~CertificateFile() override;
  CertificateFile(const CertificateFile&) = delete;
  CertificateFile& operator=(const CertificateFile&) = delete;

  const CertificateJson& skeleton() const override;
  std::size_t streamed_count(const std::string& key) const override;
  void for_each_streamed(const std::string& key, const EntryVisitor& f) const override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// The certificate at `path`, read and validated as CertificateFile does.
std::unique_ptr<CertificateFile> read_certificate(const std::string& path);

}  // namespace cubemono
