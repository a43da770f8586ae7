// setplay-peer tinyxml2|pugixml FILE: what a peer XML library does with FILE
// when a program asks it for a DOM, as one fresh process, so that run_bench.py
// can time it and read its peak RSS exactly as it does for setplaytool.
//   tinyxml2  XMLDocument::LoadFile (the library reads the file itself)
//   pugixml   xml_document::load_file with the default options
// The document is walked once (top-level elements counted) so that nothing is
// skipped lazily, then destroyed. Prints one `key=value` line on stdout:
//   peer=NAME input_bytes=N items=N parse_ms=T peak_rss_kib=K
// parse_ms is measured inside the process (load + walk, no process start-up);
// run_bench.py reports the wall time of the whole process instead.
// `setplay-peer none` returns at once: the start-up of a process that loads
// libstdc++ and tinyxml2 as shared libraries, as setplaytool does (and
// pugixml, where it was found), for run_bench.py's start-up rows.
// Exit status: 0 parsed, 1 the file does not parse, 2 usage or unreadable
// file, 77 the peer was not built in (pugixml missing at configure time).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <string_view>

#include <tinyxml2.h>
#ifdef SETPLAY_HAVE_PUGIXML
#include <pugixml.hpp>
#endif

namespace {

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

long file_size(const char* path) {
  std::FILE* in = std::fopen(path, "rb");
  if (in == nullptr) return -1;
  long size = std::fseek(in, 0, SEEK_END) == 0 ? std::ftell(in) : -1;
  std::fclose(in);
  return size;
}

struct Parsed {
  bool ok = false;
  long items = 0;
};

Parsed parse_tinyxml2(const char* path) {
  tinyxml2::XMLDocument doc;
  Parsed r;
  r.ok = doc.LoadFile(path) == tinyxml2::XML_SUCCESS && doc.RootElement() != nullptr;
  if (!r.ok) {
    std::fprintf(stderr, "setplay-peer: tinyxml2: %s\n", doc.ErrorStr());
    return r;
  }
  for (auto* e = doc.RootElement()->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) ++r.items;
  return r;
}

#ifdef SETPLAY_HAVE_PUGIXML
Parsed parse_pugixml(const char* path) {
  pugi::xml_document doc;
  Parsed r;
  pugi::xml_parse_result result = doc.load_file(path);
  r.ok = static_cast<bool>(result) && doc.document_element();
  if (!r.ok) {
    std::fprintf(stderr, "setplay-peer: pugixml: %s at offset %td\n", result.description(), result.offset);
    return r;
  }
  for (pugi::xml_node e = doc.document_element().first_child(); e; e = e.next_sibling()) {
    if (e.type() == pugi::node_element) ++r.items;
  }
  return r;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string_view(argv[1]) == "none") return 0;
  if (argc != 3) {
    std::fputs("usage: setplay-peer tinyxml2|pugixml FILE | none\n", stderr);
    return 2;
  }
  std::string_view peer = argv[1];
  const char* path = argv[2];
  long input = file_size(path);
  if (input < 0) {
    std::perror(path);
    return 2;
  }
  auto start = std::chrono::steady_clock::now();
  Parsed parsed;
  if (peer == "tinyxml2") {
    parsed = parse_tinyxml2(path);
  } else if (peer == "pugixml") {
#ifdef SETPLAY_HAVE_PUGIXML
    parsed = parse_pugixml(path);
#else
    std::fputs("setplay-peer: built without pugixml (not found at configure time)\n", stderr);
    return 77;
#endif
  } else {
    std::fprintf(stderr, "setplay-peer: unknown peer '%s'\n", argv[1]);
    return 2;
  }
  std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
  if (!parsed.ok) return 1;
  std::printf("peer=%s input_bytes=%ld items=%ld parse_ms=%.3f peak_rss_kib=%ld\n", argv[1], input, parsed.items,
              elapsed.count(), peak_rss_kib());
  return 0;
}
