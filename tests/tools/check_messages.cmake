# Messages name no internal C++ class (issue 17, item 4): an exception thrown by the project's
# own code must not start with a class name ("VideoEncoder: ...", "PhysicsWorld::step: ..."),
# because the command line prints what() after "formsim: " to a user who knows no classes.
#   cmake -DSOURCE_DIR=<repo> -P tests/tools/check_messages.cmake
# Checked: every `throw T("...` (the literal may start on the next line) in the project's
# sources whose text starts with a capitalised identifier, optionally `::name`, then ": ".
# Fails with the file and the start of each such message.
cmake_minimum_required(VERSION 3.20)
set(errors "")
foreach(folder core physics render tools)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/${folder}/*.cpp" "${SOURCE_DIR}/${folder}/*.hpp")
  foreach(source IN LISTS sources)
    file(READ "${source}" text)
    string(REGEX MATCHALL "throw [A-Za-z_:]+\\([ \t\r\n]*\"[A-Z][A-Za-z0-9_]*(::[A-Za-z0-9_]+)?: " hits "${text}")
    foreach(hit IN LISTS hits)
      file(RELATIVE_PATH rel "${SOURCE_DIR}" "${source}")
      string(REGEX REPLACE "[ \t\r\n]+" " " hit "${hit}")
      string(APPEND errors "${rel}: ${hit}...: a message that starts with a class name\n")
    endforeach()
  endforeach()
endforeach()
if(errors)
  message(FATAL_ERROR "check_messages: say what is wrong in the user's words, not which class found it:\n${errors}")
endif()
message(STATUS "check_messages: no thrown message starts with a class name")
