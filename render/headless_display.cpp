#include "render/headless_display.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <vtkRenderingOpenGLConfigure.h>

namespace gustwb::render {

namespace {

// The Xvfb on PATH, or "".
std::string findXvfb() {
  const char* path = std::getenv("PATH");
  std::string folders = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= folders.size()) {
    const std::size_t end = std::min(folders.find(':', start), folders.size());
    const std::string candidate = folders.substr(start, end - start) + "/Xvfb";
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

}  // namespace

HeadlessDisplay::HeadlessDisplay() {
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
  available_ = true;
  how_ = "VTK's own off-screen context (OSMesa or EGL)";
  return;
#else
  if (const char* display = std::getenv("DISPLAY"); display && *display) {
    available_ = true;
    how_ = fmt::format("the display {} of the session", display);
    return;
  }
  const std::string xvfb = findXvfb();
  if (xvfb.empty()) {
    reason_ =
        "no images: this VTK draws through X only, DISPLAY is not set, and there is no Xvfb "
        "on PATH to start (Debian package xvfb)";
    return;
  }
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    reason_ = fmt::format("no images: cannot start Xvfb: pipe: {}", std::strerror(errno));
    return;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    reason_ = fmt::format("no images: cannot start Xvfb: fork: {}", std::strerror(errno));
    ::close(fds[0]);
    ::close(fds[1]);
    return;
  }
  if (pid == 0) {
    // The child: Xvfb writes the display number it took to fds[1] once it is ready. It dies with
    // gustwb however gustwb dies (SIGKILL too: the parent-death signal), and if gustwb died
    // before this line, at once.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    ::close(fds[0]);
    ::fcntl(fds[1], F_SETFD, 0);  // keep it across exec
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, STDIN_FILENO);
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    ::setsid();  // a signal to the run's terminal does not reach it before the run ends
    const std::string fd = std::to_string(fds[1]);
    ::execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24",
            "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  xvfb_ = pid;
  // Wait (at most 20 s) for the display number.
  std::string number;
  pollfd p{fds[0], POLLIN, 0};
  for (int waited = 0; waited < 200; ++waited) {
    const int ready = ::poll(&p, 1, 100);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buffer[32];
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    number.append(buffer, std::size_t(n));
    if (number.find('\n') != std::string::npos) break;
  }
  ::close(fds[0]);
  while (!number.empty() && (number.back() == '\n' || number.back() == ' ')) number.pop_back();
  if (number.empty()) {
    reason_ = "no images: the private Xvfb did not start (no display number within 20 s)";
    ::kill(xvfb_, SIGTERM);
    ::waitpid(xvfb_, nullptr, 0);
    xvfb_ = -1;
    return;
  }
  if (const char* old = std::getenv("DISPLAY")) old_display_ = old;
  ::setenv("DISPLAY", (":" + number).c_str(), 1);
  available_ = true;
  how_ = fmt::format("a private Xvfb on :{} (pid {})", number, pid);
#endif
}

HeadlessDisplay::~HeadlessDisplay() {
  if (xvfb_ <= 0) return;
  ::kill(xvfb_, SIGTERM);
  ::waitpid(xvfb_, nullptr, 0);
  if (old_display_)
    ::setenv("DISPLAY", old_display_->c_str(), 1);
  else
    ::unsetenv("DISPLAY");
}

}  // namespace gustwb::render
