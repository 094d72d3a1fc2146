// make-certificates (the generators, proofs/) and check-certificate (the independent checker, certify/).
#include "commands/commands.h"

#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli/run.h"
#include "cubemono/certify/check_certificate.h"
#include "cubemono/io/bounded_file.h"
#include "cubemono/io/certificate_file.h"
#include "cubemono/output/command_reports.h"
#include "cubemono/proofs/certificates.h"
#include "cubemono/proofs/lll_certificates.h"

namespace cubemono::cli {

Command declare_make_certificates(CLI::App& app) {
  auto* sub = app.add_subcommand("make-certificates", "write one certificate per exact claim into DIR");
  auto out = std::make_shared<std::string>("proofs");
  auto mmax = std::make_shared<long>(kCertificateBranchingMmax);
  auto lll_mmax = std::make_shared<long>(kLllCertificateMmax);
  sub->add_option("--out", *out, "output directory")->check(non_empty());
  sub->add_option("--Mmax", *mmax, "the branching certificate covers M = 0..N")->check(integer_in(0, 10000));
  sub->add_option("--lll-Mmax", *lll_mmax, "DIR/lowest_landau_level/ covers M = 0..N (default " +
                                               std::to_string(kLllCertificateMmax) + ")")
      ->check(integer_in(0, kMaxLllProofM));
  sub->footer("Writes the exact certificates into DIR and the numerical lowest-Landau-level ones (one per M, at the\n"
              "N_d of verify-branching's ladder rule) into DIR/lowest_landau_level/.");
  return [=] {
    std::cerr << "make-certificates: building certificates (a few seconds)\n";
    std::vector<std::pair<std::string, std::string>> files, levels;
    for (const auto& [name, c] : make_certificates(*mmax)) files.emplace_back(name, serialize_certificate(c));
    for (const auto& [name, c] : make_lll_certificates(*lll_mmax)) levels.emplace_back(name, serialize_certificate(c));
    // One write for both folders, so that a failure leaves neither changed.
    std::vector<std::pair<std::string, std::string>> all = files;
    for (const auto& [name, content] : levels) all.emplace_back("lowest_landau_level/" + name, content);
    write_files(*out, all);
    print(text_wrote(*out, files) + text_wrote(*out + "/lowest_landau_level", levels));
    return 0;
  };
}

Command declare_check_certificate(CLI::App& app) {
  auto* sub = app.add_subcommand("check-certificate", "re-check certificates through the independent checker");
  auto files = std::make_shared<std::vector<std::string>>();
  auto format = std::make_shared<std::string>();
  auto schema = std::make_shared<std::string>();
  std::string kinds;
  for (const std::string& k : certificate_kinds()) kinds += (kinds.empty() ? "" : ", ") + k;
  sub->add_option("FILE", *files, "certificate files (JSON, regular files of at most 8 MiB, no key twice in an object)")->check(non_empty());
  sub->add_option("--schema", *schema, "print the JSON Schema of a certificate kind and exit (" + kinds + ")")
      ->check(CLI::IsMember(certificate_kinds()));
  format_option(sub, *format, {"text", "json"});
  sub->footer("Each file is first validated against its kind's schema (fields, types, lengths, ranges, indices),\n"
              "then every claim is recomputed. Exit status: 0 all hold, 1 a well-formed certificate's claim fails,\n"
              "2 a file cannot be read, is not JSON or is not a well-formed certificate (the message names the\n"
              "file, the JSON pointer of the first bad value and what was expected there).");
  return [=] {
    if (!schema->empty()) {
      if (!files->empty()) throw UsageError("--schema takes no certificate files");
      print(certificate_schema(*schema).dump(2) + "\n");
      return 0;
    }
    if (files->empty()) throw UsageError("no certificate files given (FILE is required)");
    CertificateResults results;
    // read_certificate refuses what is not a well-formed certificate (bad input, exit 2); a
    // refuted claim is check_certificate's answer (exit 1). Neither of the two throws otherwise.
    for (const std::string& path : *files) results.emplace_back(path, check_certificate(*read_certificate(path)));
    if (*format == "json") print_json(json_certificate_checks(results));
    else print(text_certificate_checks(results));
    for (const auto& r : results)
      if (!r.second.holds()) return 1;
    return 0;
  };
}

}  // namespace cubemono::cli
