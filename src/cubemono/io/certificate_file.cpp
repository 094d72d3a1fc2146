#include "cubemono/io/certificate_file.h"

#include <algorithm>
#include <exception>
#include <istream>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "cubemono/core/json.h"
#include "cubemono/core/json_input.h"
#include "cubemono/io/bounded_file.h"

namespace cubemono {

namespace {

// The certificate as JSON events (nlohmann-json's SAX interface), built into values only where
// they are kept. Two modes: the skeleton (everything, except that a streamed array's entries are
// counted and dropped) and the entries of one streamed array (each built, handed over, dropped;
// everything else dropped unbuilt). Keys are checked for repeats wherever values are built, and so
// everywhere across the two modes.
class CertificateReader : public nlohmann::json_sax<Json> {
 public:
  // Skeleton mode.
  CertificateReader() = default;
  // Entries mode: f(i, entry) for each entry of data[key].
  CertificateReader(const std::string& key, const CertificateSource::EntryVisitor& f) : entries_key_(&key), visit_(&f) {}

  Json skeleton;
  std::map<std::string, std::size_t> counts;  // entries of each streamed array (skeleton mode)
  std::exception_ptr visitor_error;           // what the visitor threw (entries mode)

  bool null() override { return scalar(Json(nullptr)); }
  bool boolean(bool v) override { return scalar(Json(v)); }
  bool number_integer(number_integer_t v) override { return scalar(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return scalar(Json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return scalar(Json(v)); }
  bool string(string_t& v) override { return scalar(Json(std::move(v))); }
  bool binary(binary_t&) override { throw std::invalid_argument("binary data, which JSON text cannot hold"); }

  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    if (f.node != nullptr && !f.keys.insert(k).second) throw DuplicateJsonKey(k);
    f.key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    throw std::invalid_argument(e.what());
  }

 private:
  struct Frame {
    bool object = false;
    bool streamed = false;       // data[key], the streamed array itself
    std::string key;             // object: the key of the value read now
    std::size_t index = 0;       // array: the number of values begun in it
    std::set<std::string> keys;  // object: the keys seen, when built
    Json* node = nullptr;        // the container built, or null where nothing is kept
  };

  bool entries_mode() const { return entries_key_ != nullptr; }

  // The JSON pointer of the value being read, for messages.
  std::string pointer() const {
    std::string at;
    for (const Frame& f : frames_) at = f.object ? pointer_child(at, f.key) : pointer_child(at, f.index == 0 ? 0 : f.index - 1);
    return at;
  }

  // Counts a value kept and refuses the one past the budget of what it belongs to.
  void count_kept() {
    const bool in_entry = in_entry_;
    std::size_t& n = in_entry ? entry_values_ : skeleton_values_;
    const std::size_t limit = in_entry ? kMaxEntryValues : kMaxSkeletonValues;
    if (++n > limit)
      throw MalformedCertificate(pointer(), in_entry ? "an entry of at most " + std::to_string(limit) + " values (more than any certificate's)"
                                                     : "at most " + std::to_string(limit) + " values outside data/rows and data/lattices "
                                                       "(more than any certificate holds)");
  }

  // Places a new value where the reader stands; returns where it was kept (null if it was not).
  Json* place(Json&& v) {
    if (frames_.empty()) {
      if (entries_mode()) return nullptr;
      skeleton = std::move(v);
      count_kept();
      return &skeleton;
    }
    Frame& parent = frames_.back();
    if (!parent.object) ++parent.index;
    if (parent.streamed) {
      if (!entries_mode()) {
        ++counts[frames_[1].key];
        return nullptr;
      }
      entry_ = std::move(v);
      in_entry_ = true;
      entry_values_ = 0;
      count_kept();
      return &entry_;
    }
    if (parent.node == nullptr) return nullptr;
    if (!parent.object && parent.index > kMaxArrayValues)
      throw MalformedCertificate(pointer(), "an array of at most " + std::to_string(kMaxArrayValues) + " values (the streamed arrays apart)");
    count_kept();
    if (parent.object) {
      Json& slot = (*parent.node)[parent.key];
      slot = std::move(v);
      return &slot;
    }
    parent.node->push_back(std::move(v));
    return &parent.node->back();
  }

  // An entry of the streamed array is complete when the reader is back at that array. What the
  // visitor throws (a check's own exception, a malformed entry) is kept and the reading stopped
  // (false), so that it reaches the caller as itself, not as a reading error.
  bool entry_done() {
    if (entries_mode() && in_entry_ && !frames_.empty() && frames_.back().streamed) {
      in_entry_ = false;
      try {
        (*visit_)(frames_.back().index - 1, entry_);
      } catch (...) {
        visitor_error = std::current_exception();
        return false;
      }
      entry_ = Json();
    }
    return true;
  }

  bool scalar(Json&& v) {
    place(std::move(v));
    return entry_done();
  }

  bool open(bool object) {
    if (frames_.size() >= kMaxCertificateDepth)
      throw MalformedCertificate(pointer(), "values nested at most " + std::to_string(kMaxCertificateDepth) + " deep");
    const auto& streamed_keys = certificate_streamed_keys();
    const bool streamed = !object && frames_.size() == 2 && frames_[0].object && frames_[0].key == "data" && frames_[1].object &&
                          std::find(streamed_keys.begin(), streamed_keys.end(), frames_[1].key) != streamed_keys.end();
    Json* node = place(object ? Json::object() : Json::array());
    Frame f;
    f.object = object;
    f.streamed = streamed;
    // The streamed array of the entries mode is not built, only its entries.
    f.node = streamed && entries_mode() ? nullptr : node;
    if (streamed && entries_mode() && frames_[1].key != *entries_key_) f.streamed = false;  // another array: skipped
    frames_.push_back(std::move(f));
    return true;
  }

  bool close() {
    frames_.pop_back();
    return entry_done();
  }

  const std::string* entries_key_ = nullptr;
  const CertificateSource::EntryVisitor* visit_ = nullptr;
  std::vector<Frame> frames_;
  Json entry_;
  bool in_entry_ = false;
  std::size_t skeleton_values_ = 0, entry_values_ = 0;
};

}  // namespace

struct CertificateFile::State {
  State(const std::string& p) : path(p), buffer(p, kMaxCertificateBytes, "certificate") {}
  std::string path;
  BoundedFileBuffer buffer;
  Json skeleton;
  std::map<std::string, std::size_t> counts;

  // One reading of the whole file by `reader`; every failure an std::invalid_argument naming the file.
  void read(CertificateReader& reader) {
    buffer.rewind();
    std::istream in(&buffer);
    try {
      Json::sax_parse(in, &reader);
    } catch (const MalformedCertificate&) {
      throw;
    } catch (const std::invalid_argument& e) {
      // A read that failed names the file already; a syntax error or a repeated key does not.
      const std::string what = e.what();
      if (what.find(path) != std::string::npos) throw;
      throw std::invalid_argument("certificate '" + path + "' is not valid JSON: " + what);
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument("certificate '" + path + "' is not valid JSON: " + e.what());
    }
    if (reader.visitor_error) std::rethrow_exception(reader.visitor_error);
  }
};

CertificateFile::CertificateFile(const std::string& path) : state_(std::make_unique<State>(path)) {
  try {
    CertificateReader reader;
    state_->read(reader);
    state_->skeleton = std::move(reader.skeleton);
    state_->counts = std::move(reader.counts);
    validate_certificate(*this);
  } catch (const MalformedCertificate& e) {
    throw std::invalid_argument("certificate '" + path + "' is malformed at " + e.what());
  }
}

CertificateFile::~CertificateFile() = default;

const CertificateJson& CertificateFile::skeleton() const { return state_->skeleton; }

std::size_t CertificateFile::streamed_count(const std::string& key) const {
  auto it = state_->counts.find(key);
  return it == state_->counts.end() ? 0 : it->second;
}

void CertificateFile::for_each_streamed(const std::string& key, const EntryVisitor& f) const {
  CertificateReader reader(key, f);
  state_->read(reader);
}

std::unique_ptr<CertificateFile> read_certificate(const std::string& path) { return std::make_unique<CertificateFile>(path); }

}  // namespace cubemono
