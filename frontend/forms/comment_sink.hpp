// Comments not owned by the token or element that starts a commentable node
// go to the innermost commentable node being built: while a sink lives, its
// owner (a reader) routes them to `comments`.
#pragma once

#include "setplay/ir/ir.hpp"

namespace setplay::forms {

template <typename Owner>
class CommentSink {
 public:
  CommentSink(Owner& owner, ir::Comments& comments) : owner_(owner) { owner_.push_sink(comments); }
  ~CommentSink() { owner_.pop_sink(); }
  CommentSink(const CommentSink&) = delete;
  CommentSink& operator=(const CommentSink&) = delete;

 private:
  Owner& owner_;
};

}  // namespace setplay::forms
