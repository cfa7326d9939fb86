# Run after fastddsgen: the generated constructors of every type call
# registerwnsTypes(), which adds all type objects to the factory again each
# time (a mutex and map lookups per constructed sample, and per element of a
# sequence: a third of wns-record's CPU time). This wraps its body so it runs
# once, thread-safely, as a function-local static.
# usage: cmake -DFILE=.../wnsTypeObject.cxx -P register_once.cmake
file(READ ${FILE} text)
set(head "void registerwnsTypes()\n{\n")
string(FIND "${text}" "${head}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "register_once.cmake: no registerwnsTypes() definition in ${FILE}")
endif()
string(REPLACE "${head}"
  "static void register_wns_types_body();\nvoid registerwnsTypes()\n{\n    static const bool registered = (register_wns_types_body(), true);\n    (void)registered;\n}\nstatic void register_wns_types_body()\n{\n"
  text "${text}")
file(WRITE ${FILE} "${text}")
