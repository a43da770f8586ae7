// What robot firmware does with the embedded reader, and nothing else: open a
// playbook, find a setplay by id, walk every step, participant, transition,
// directive and action, look a role name up. No C library, so that it builds
// freestanding for a Cortex-M4 as well as for the host. embedded_code_size.py
// compiles it for both and reports the reader's code, data and stack.
#include "setplay/embedded/reader.hpp"

extern "C" unsigned firmware_walk(const uint8_t* data, size_t size, uint32_t id) {
  static setplay::embedded::Playbook pb;  // firmware keeps it in static memory
  if (!pb.open(data, size)) return pb.error().offset;
  unsigned sum = 0;
  setplay::embedded::Setplay sp;
  if (pb.find(id, sp)) {
    setplay::embedded::Step st;
    for (auto steps = sp.steps(); steps.next(st);) {
      sum += st.id + static_cast<unsigned>(st.wait_time.approx());
      setplay::embedded::Participant p;
      for (auto ps = st.participants(); ps.next(p);) {
        const char* name = nullptr;
        uint32_t size_of_name = 0;
        if (p.player.is_role && pb.string(p.player.role, name, size_of_name)) sum += size_of_name;
      }
      setplay::embedded::Transition t;
      for (auto ts = st.transitions(); ts.next(t);) {
        setplay::embedded::Directive d;
        for (auto ds = t.directives(); ds.next(d);) {
          setplay::embedded::Action a;
          for (auto as = d.actions(); as.next(a);) sum += a.tag;
        }
      }
    }
  }
  for (auto it = pb.setplays(); it.next(sp);) sum += sp.step_count;
  return sum;
}
