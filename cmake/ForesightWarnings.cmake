# Warnings and sanitizers in one place; applied per target with foresight_set_warnings().
# FORESIGHT_WERROR (CI: scripts/test.sh) turns every warning into an error.
# Third-party headers come in as system headers (imported targets, and
# SYSTEM for OMPL's variables), so only the project's own code is judged.
option(FORESIGHT_WERROR "Treat compiler warnings as errors" OFF)

set(FORESIGHT_WARNING_FLAGS
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-qual -Wformat=2
    -Wimplicit-fallthrough -Wmisleading-indentation -Wduplicated-cond -Wduplicated-branches -Wlogical-op
    -Wredundant-decls -Wno-unused-parameter)
# Not -Wnull-dereference: GCC 12 raises it inside inlined libstdc++ and CGAL
# code (istreambuf_iterator, Compact_container), which no change of ours fixes.

function(foresight_set_warnings target)
  target_compile_options(${target} PRIVATE ${FORESIGHT_WARNING_FLAGS})
  if(FORESIGHT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
    # Instrumented code changes what GCC's flow analysis sees: with the
    # sanitizers it calls CGAL's own Line_2() in Epic_converter "maybe
    # uninitialized" (visibility_cgal.cpp). Kept a warning there, not an error.
    if(FORESIGHT_SANITIZE)
      target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
    endif()
  endif()
endfunction()

if(FORESIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
