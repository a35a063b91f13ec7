// Routes the library's log messages into Python's `logging` (logger "sinc").
// Every bound call that can log releases the GIL first, so taking the GIL here cannot deadlock.
#include "sinc/log.h"

#include "common.h"

namespace sinc_py {

void bind_log(py::module_& mod) {
  mod.def("log_to_python", [](bool enabled) {
    if (!enabled) {
      sinc::log_set_callback({});
      return;
    }
    sinc::log_set_callback([](sinc::LogLevel level, const std::string& message) {
      if (!Py_IsInitialized()) return;
      py::gil_scoped_acquire gil;
      try {
        static const int levels[] = {10, 20, 30, 40};  // logging.DEBUG .. logging.ERROR
        py::module_::import("logging").attr("getLogger")("sinc").attr("log")(levels[level], message);
      } catch (const py::error_already_set&) {
        // Logging must never turn into an error of the computation that logged.
      }
    });
  }, py::arg("enabled") = true, "Send native log messages to logging.getLogger('sinc') (False: silence them).");
  // Python may be finalising when native code logs for the last time: fall back to stderr then.
  py::module_::import("atexit").attr("register")(py::cpp_function([] {
    sinc::log_set_callback([](sinc::LogLevel level, const std::string& msg) {
      if (level >= sinc::SINC_LOG_WARN) std::fprintf(stderr, "sinc: %s\n", msg.c_str());
    });
  }));
}

}  // namespace sinc_py
