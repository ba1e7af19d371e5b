# os/: the operating-system boundary, POSIX and the standard library only. The one way formsim
# starts a program (process.hpp), the one way it creates files in an output folder (dir.hpp),
# the one way it reads a file of a folder it did not write (read_file.hpp),
# and the process-wide signal and standard-stream set-up (signals.hpp). docs/security.md says
# why each is as it is.
add_library(formsim_os STATIC process.cpp dir.cpp read_file.cpp signals.cpp)
add_library(formsim::os ALIAS formsim_os)
target_include_directories(formsim_os PUBLIC ${FORMSIM_TOOLS_INCLUDES})
target_link_libraries(formsim_os PRIVATE $<BUILD_INTERFACE:formsim_warnings>)
