#pragma once
/// \file verdict.h
/// The one shape of every check's outcome in cubemono. A Check is one named claim with its
/// Verdict: it holds, it fails (with the first counterexample in `detail`), or it is inconclusive
/// (the computation could not decide, with the reason in `detail`; never reported as holding).
/// A CheckList collects the checks of one run; its verdict fails if any check fails, else is
/// inconclusive if any check is (or if nothing was checked), else holds. The output layer renders
/// these; the library only computes them. A reason, wherever a result carries one, is named
/// `detail` as here.
#include <string>
#include <utility>
#include <vector>

namespace cubemono {

enum class Verdict { Holds, Fails, Inconclusive };

/// The two renderings of a verdict, and the only ones (README, "Glossary"):
/// "holds", "fails", "inconclusive" for machines (every JSON "verdict" field), and
/// "PASS", "FAIL", "UNDECIDED" for people (every text report's verdicts and check lines).
inline const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Holds: return "holds";
    case Verdict::Fails: return "fails";
    case Verdict::Inconclusive: return "inconclusive";
  }
  return "?";
}
inline const char* verdict_word(Verdict v) {
  switch (v) {
    case Verdict::Holds: return "PASS";
    case Verdict::Fails: return "FAIL";
    case Verdict::Inconclusive: return "UNDECIDED";
  }
  return "?";
}

struct Check {
  std::string name;                          // what is claimed, as a sentence fragment
  Verdict verdict = Verdict::Inconclusive;
  std::string detail;                        // the counterexample or the reason; empty when it holds

  bool holds() const { return verdict == Verdict::Holds; }
  bool fails() const { return verdict == Verdict::Fails; }
};

/// The verdict of two claims together: fails if either fails, else inconclusive if either is.
inline Verdict combine(Verdict a, Verdict b) {
  if (a == Verdict::Fails || b == Verdict::Fails) return Verdict::Fails;
  if (a == Verdict::Inconclusive || b == Verdict::Inconclusive) return Verdict::Inconclusive;
  return Verdict::Holds;
}

/// A check decided by `holds`; `failure` says where it failed (kept only when it did).
inline Check make_check(bool holds, std::string name, std::string failure = {}) {
  return {std::move(name), holds ? Verdict::Holds : Verdict::Fails, holds ? std::string() : std::move(failure)};
}

/// A check whose computation returns "" when the claim holds, or the first failure.
inline Check check_from_failure(std::string name, std::string failure) {
  const bool holds = failure.empty();
  return make_check(holds, std::move(name), std::move(failure));
}

class CheckList {
 public:
  void add(Check c) { checks_.push_back(std::move(c)); }
  void add(bool holds, std::string name, std::string failure = {}) {
    checks_.push_back(make_check(holds, std::move(name), std::move(failure)));
  }
  void append(const CheckList& other) { checks_.insert(checks_.end(), other.checks_.begin(), other.checks_.end()); }

  Verdict verdict() const {
    if (checks_.empty()) return Verdict::Inconclusive;
    Verdict v = Verdict::Holds;
    for (const Check& c : checks_) v = combine(v, c.verdict);
    return v;
  }
  bool holds() const { return verdict() == Verdict::Holds; }
  const std::vector<Check>& checks() const& { return checks_; }
  // A temporary's checks by value, so that `for (const Check& c : f().checks())` is safe.
  std::vector<Check> checks() && { return std::move(checks_); }
  std::size_t size() const { return checks_.size(); }

 private:
  std::vector<Check> checks_;
};

}  // namespace cubemono
