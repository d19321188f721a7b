// Internal to src/picture: an X display to render on. The one in $DISPLAY when it answers; otherwise an Xvfb
// started for the lifetime of this object (on the first free display number, found by Xvfb itself) and stopped by
// the destructor. VTK's X render window aborts the process when it cannot connect, so this must run first.
#pragma once
#include <sys/types.h>

#include <string>

namespace hexdom::detail {

class RenderDisplay {
 public:
  // Throws Error(write_failed) naming `what` (the file to be rendered) when no display can be had.
  explicit RenderDisplay(const std::string& what);
  ~RenderDisplay();
  RenderDisplay(const RenderDisplay&) = delete;
  RenderDisplay& operator=(const RenderDisplay&) = delete;

 private:
  pid_t xvfb_ = -1;
  std::string saved_display_;
  bool had_display_ = false;
};

}  // namespace hexdom::detail
