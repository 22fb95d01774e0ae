#include "api/json/json_input.hpp"

namespace dambreak::api {

namespace {

using nlohmann::json;

// Builds nothing: counts the nesting and keeps the first error.
class DepthCounter : public nlohmann::json_sax<json> {
 public:
  explicit DepthCounter(int max_depth) : max_(max_depth) {}
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return enter(); }
  bool key(string_t&) override { return true; }
  bool end_object() override { return leave(); }
  bool start_array(std::size_t) override { return enter(); }
  bool end_array() override { return leave(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
    // Both syntax errors and out-of-range numbers (1e400) arrive here.
    error_ = e.what(), at_ = position;
    return false;
  }
  const std::string& error() const { return error_; }
  std::size_t at() const { return at_; }
  bool too_deep() const { return too_deep_; }

 private:
  bool enter() {
    if (++depth_ <= max_) return true;
    too_deep_ = true;
    return false;
  }
  bool leave() {
    --depth_;
    return true;
  }
  int max_, depth_ = 0;
  bool too_deep_ = false;
  std::string error_;
  std::size_t at_ = 0;
};

}  // namespace

json parse_json_input(const std::string& text, int max_depth) {
  DepthCounter counter(max_depth);
  const bool ok = json::sax_parse(text, &counter);
  if (counter.too_deep())
    throw JsonInputError("JSON nested deeper than " + std::to_string(max_depth) + " levels (arrays and objects within each other)", 0);
  if (!ok) throw JsonInputError(counter.error().empty() ? "malformed JSON" : counter.error(), counter.at());
  return json::parse(text);
}

}  // namespace dambreak::api
