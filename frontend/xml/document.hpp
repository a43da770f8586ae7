// The XML reader's entry points besides read_xml (setplay/frontend/read.hpp),
// without tinyxml2: for the streaming verbs and for the tests.
#pragma once

#include "setplay/frontend/read.hpp"

namespace setplay::xml {

// read_xml, handing each setplay over as it is read (read_source_each): one
// child of the root is parsed at a time where the document allows it.
ir::Comments read_xml_each(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                           const SetplayHandler& handle, const ReadOptions& options);

// The same through one DOM of the whole document, as before the pieces: the
// tests check that both report the same, byte for byte.
ir::Comments read_xml_each_whole(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                                 const SetplayHandler& handle, const ReadOptions& options);

}  // namespace setplay::xml
