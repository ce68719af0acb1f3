#include "control/protocol.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

namespace facestyler::control {

namespace {

using nlohmann::json;

constexpr std::array<std::pair<Op, std::string_view>, 10> kOps{{{Op::Auth, "auth"},
                                                                {Op::Say, "say"},
                                                                {Op::SayAudio, "say_audio"},
                                                                {Op::Stop, "stop"},
                                                                {Op::Emotion, "emotion"},
                                                                {Op::Look, "look"},
                                                                {Op::Fap, "fap"},
                                                                {Op::Camera, "camera"},
                                                                {Op::Environment, "environment"},
                                                                {Op::Quit, "quit"}}};

// What a message quotes back in an error: at most 60 characters of it.
std::string excerpt(std::string_view s) {
  if (s.size() <= 60) return std::string(s);
  return std::string(s.substr(0, 57)) + "... (" + std::to_string(s.size()) + " bytes)";
}

std::string shown(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

struct Reader {
  const json& object;
  std::string error;

  const json* field(const char* key) const {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }
  bool fail(std::string why) {
    if (error.empty()) error = std::move(why);
    return false;
  }
  void text(const char* key, std::string& out, bool required = false) {
    const json* v = field(key);
    if (!v) {
      if (required) fail(std::string("\"") + key + "\" is missing");
      return;
    }
    if (!v->is_string()) {
      fail(std::string("\"") + key + "\" must be a string");
      return;
    }
    out = v->get<std::string>();
    if (required && out.find_first_not_of(" \t\r\n") == std::string::npos)
      fail(std::string("\"") + key + "\" is empty");
  }
  void number(const char* key, double& out, double lo, double hi) {
    const json* v = field(key);
    if (!v) return;
    if (!v->is_number()) {
      fail(std::string("\"") + key + "\" must be a number");
      return;
    }
    const double d = v->get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) {
      fail(std::string("\"") + key + "\" must lie in " + shown(lo) + ".." + shown(hi));
      return;
    }
    out = d;
  }
  void flag(const char* key, bool& out) {
    const json* v = field(key);
    if (!v) return;
    if (!v->is_boolean()) {
      fail(std::string("\"") + key + "\" must be true or false");
      return;
    }
    out = v->get<bool>();
  }
  // Base64 (RFC 4648, padded or not; no line breaks): its characters checked here, decoded by who plays it.
  void base64(const char* key, std::string& out) {
    text(key, out);
    if (!error.empty() || !field(key)) return;
    size_t pad = 0;
    for (char c : out) {
      const bool letter =
          (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
      if (c == '=') ++pad;
      else if (!letter || pad) {
        fail(std::string("\"") + key + "\" is not base64 (the letters, digits, '+' and '/', then up to two '=')");
        return;
      }
    }
    if (pad > 2 || out.size() % 4 == 1) fail(std::string("\"") + key + "\" is not base64 (its length is wrong)");
    else if (out.empty())
      fail(std::string("\"") + key + "\" is empty");
  }
  void mode(bool& interrupt) {
    std::string m;
    text("mode", m);
    if (m.empty() || m == "queue") return;
    if (m == "interrupt") {
      interrupt = true;
      return;
    }
    fail("\"mode\" must be \"queue\" or \"interrupt\", not \"" + excerpt(m) + "\"");
  }
};

}  // namespace

std::string_view nameOf(Op op) {
  for (const auto& [o, name] : kOps)
    if (o == op) return name;
  return "?";
}

Parsed parseLine(std::string_view line) {
  Parsed out;
  if (line.size() > kMaxLine) {
    out.error = "the line is " + std::to_string(line.size()) + " bytes; at most " + std::to_string(kMaxLine);
    return out;
  }
  json doc = json::parse(line, nullptr, false);
  if (doc.is_discarded()) {
    out.error = "not JSON: \"" + excerpt(line) + "\"";
    return out;
  }
  if (!doc.is_object()) {
    out.error = "a message is a JSON object with \"id\" and \"op\"";
    return out;
  }
  const auto id = doc.find("id");
  if (id == doc.end()) {
    out.error = "\"id\" is missing (a number or a string, echoed in the answers)";
    return out;
  }
  if (!id->is_number() && !id->is_string()) {
    out.error = "\"id\" must be a number or a string";
    return out;
  }
  if (id->is_string() && id->get_ref<const std::string&>().size() > 256) {
    out.error = "\"id\" is longer than 256 characters";
    return out;
  }
  out.id = id->dump();
  const auto op = doc.find("op");
  if (op == doc.end() || !op->is_string()) {
    out.error = "\"op\" is missing or not a string";
    return out;
  }
  Message m;
  m.id = out.id;
  const std::string& name = op->get_ref<const std::string&>();
  bool known = false;
  for (const auto& [o, n] : kOps)
    if (n == name) m.op = o, known = true;
  if (!known) {
    std::string all;
    for (const auto& [o, n] : kOps) all += std::string(all.empty() ? "" : ", ") + std::string(n);
    out.error = "unknown op \"" + excerpt(name) + "\" (" + all + ")";
    return out;
  }
  Reader r{doc, {}};
  double rate = 0.0;
  switch (m.op) {
    case Op::Auth: r.text("token", m.token, true); break;
    case Op::Say:
      r.text("voice", m.voice);
      r.number("rate", rate, 80, 450);
      m.rate = int(std::lround(rate));
      r.text("emotion", m.emotion);
      r.mode(m.interrupt);
      r.flag("visemes", m.visemes);
      r.flag("stream", m.stream);
      r.flag("end", m.end);
      // A stream's piece may be empty (its end said alone), or only spaces (between words).
      if (m.stream) {
        r.text("text", m.text);
        if (!r.field("text") && !m.end) r.fail("\"text\" is missing (a stream's piece, or \"end\": true)");
      } else {
        r.text("text", m.text, true);
        if (r.field("end")) r.fail("\"end\" is for a stream's pieces (\"stream\": true)");
      }
      break;
    case Op::SayAudio:
      r.text("path", m.path);
      r.base64("data", m.data);
      r.text("transcript", m.text);
      r.text("voice", m.voice);
      r.mode(m.interrupt);
      r.flag("visemes", m.visemes);
      r.flag("stream", m.stream);
      r.flag("end", m.end);
      if (r.field("path") && r.field("data")) r.fail("give \"path\" or \"data\", not both");
      else if (!r.field("path") && !r.field("data") && !(m.stream && m.end))
        r.fail("\"path\" (a sound file) or \"data\" (its bytes, base64) is missing");
      else if (!m.stream && r.field("end"))
        r.fail("\"end\" is for a stream's pieces (\"stream\": true)");
      break;
    case Op::Stop:
    case Op::Quit: break;
    case Op::Emotion:
      r.text("name", m.emotion, true);
      r.number("intensity", m.intensity, 0.0, 1.0);
      r.number("fade", m.fade, 0.0, 60.0);
      break;
    case Op::Look:
      r.flag("camera", m.atCamera);
      r.flag("free", m.lookFree);
      r.number("yaw", m.yaw, -90.0, 90.0);
      r.number("pitch", m.pitch, -60.0, 60.0);
      if (m.atCamera && m.lookFree) r.fail("\"camera\" and \"free\" together");
      else if (!m.atCamera && !m.lookFree && !r.field("yaw") && !r.field("pitch"))
        r.fail("give \"yaw\" and \"pitch\" (degrees), \"camera\": true or \"free\": true");
      break;
    case Op::Camera:
      r.number("yaw", m.yaw, -180.0, 180.0);
      r.number("pitch", m.pitch, -89.0, 89.0);
      break;
    case Op::Environment: r.text("path", m.path, true); break;
    case Op::Fap: r.text("frames", m.fap, true); break;
  }
  if (!r.error.empty()) {
    out.error = std::string(nameOf(m.op)) + ": " + r.error;
    return out;
  }
  out.message = std::move(m);
  return out;
}

namespace {

json head(std::string_view name, std::string_view id) {
  json j;
  j["event"] = std::string(name);
  j["id"] = json::parse(id, nullptr, false);
  if (j["id"].is_discarded()) j["id"] = nullptr;
  return j;
}

}  // namespace

std::string event(std::string_view name, std::string_view id) { return head(name, id).dump(); }

std::string errorEvent(std::string_view id, std::string_view reason) {
  json j = head("error", id);
  j["reason"] = std::string(reason);
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string wordEvent(std::string_view id, size_t index, double seconds) {
  json j = head("word", id);
  j["index"] = index;
  j["time"] = std::round(seconds * 1000.0) / 1000.0;
  return j.dump();
}

std::string visemeEvent(std::string_view id, int viseme, std::string_view name, double seconds) {
  json j = head("viseme", id);
  j["viseme"] = viseme;
  j["name"] = std::string(name);
  j["time"] = std::round(seconds * 1000.0) / 1000.0;
  return j.dump();
}

}  // namespace facestyler::control
