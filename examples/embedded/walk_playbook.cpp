// Walks a binary playbook with the embedded reader, as robot firmware would:
// no heap, no exceptions, no iostreams. Prints one line per setplay, step,
// participant, transition and directive.
//
//   setplaytool encode --strip -o play.spb play.setplay
//   walk_playbook play.spb [ID]      (ID: only the setplay with that :id)
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "setplay/embedded/reader.hpp"

namespace {

unsigned char buffer[1 << 16];  // firmware would use flash or a static buffer

void print_player(const setplay::embedded::Playbook& pb, const setplay::embedded::Player& p) {
  if (!p.is_role) {
    static const char* const teams[] = {"our", "opp", "any"};
    std::printf("(player %s %u)", teams[p.team], static_cast<unsigned>(p.number));
    return;
  }
  const char* text = nullptr;
  std::uint32_t size = 0;
  if (pb.string(p.role, text, size)) std::printf("%.*s", static_cast<int>(size), text);
}

void walk(const setplay::embedded::Playbook& pb, setplay::embedded::Setplay& sp) {
  std::printf("setplay id=%ld steps=%u roles+players=%s\n", sp.has_id ? static_cast<long>(sp.id) : -1L,
              static_cast<unsigned>(sp.step_count), sp.invertible ? "invertible" : "fixed");
  setplay::embedded::Step st;
  for (auto steps = sp.steps(); steps.next(st);) {
    std::printf("  step %u wait=%g abort=%g lead=", static_cast<unsigned>(st.id),
                st.has_wait ? st.wait_time.approx() : 0.0, st.has_abort ? st.abort_time.approx() : 0.0);
    print_player(pb, st.lead);
    std::printf("%s\n", st.has_condition ? " (with condition)" : "");
    setplay::embedded::Participant part;
    for (auto parts = st.participants(); parts.next(part);) {
      std::printf("    participant ");
      print_player(pb, part.player);
      std::printf(part.has_region ? " at region tag 0x%02x\n" : "\n", part.region.tag);
    }
    setplay::embedded::Transition t;
    for (auto ts = st.transitions(); ts.next(t);) {
      static const char* const kinds[] = {"", "nextStep", "finish", "abort"};
      std::printf("    %s", kinds[t.kind]);
      if (t.kind == setplay::spb::kTransNext) std::printf(" -> %u", static_cast<unsigned>(t.next_step));
      if (t.has_condition) std::printf(" if condition tag 0x%02x", t.condition.tag);
      std::printf("\n");
      setplay::embedded::Directive d;
      for (auto ds = t.directives(); ds.next(d);) {
        std::printf("      %s, %u action(s):", d.negated ? "dont" : "do", static_cast<unsigned>(d.action_count));
        setplay::embedded::Action a;
        for (auto as = d.actions(); as.next(a);) std::printf(" 0x%02x", a.tag);
        std::printf("\n");
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: walk_playbook FILE.spb [ID]\n");
    return 2;
  }
  std::FILE* in = std::fopen(argv[1], "rb");
  if (in == nullptr) {
    std::perror(argv[1]);
    return 2;
  }
  std::size_t size = std::fread(buffer, 1, sizeof buffer, in);
  std::fclose(in);
  setplay::embedded::Playbook pb;
  if (!pb.open(buffer, size)) {
    std::fprintf(stderr, "%s:0x%x: error: invalid binary playbook (error %d)\n", argv[1],
                 static_cast<unsigned>(pb.error().offset), static_cast<int>(pb.error().error));
    return 1;
  }
  setplay::embedded::Setplay sp;
  if (argc > 2) {
    if (!pb.find(static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10)), sp)) {
      std::fprintf(stderr, "no setplay with id %s\n", argv[2]);
      return 1;
    }
    walk(pb, sp);
    return 0;
  }
  std::printf("%u setplay(s), %u strings%s\n", static_cast<unsigned>(pb.setplay_count()),
              static_cast<unsigned>(pb.string_count()), pb.stripped() ? ", stripped" : "");
  for (auto it = pb.setplays(); it.next(sp);) walk(pb, sp);
  return 0;
}
