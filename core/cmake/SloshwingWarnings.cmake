# Warnings for the project's own targets (not for the installed SDK's users). With
# SLOSHWING_WARNINGS_AS_ERRORS (on in the release preset, which `make test` and CI build) any
# warning fails the build, so that none accumulates.
option(SLOSHWING_WARNINGS_AS_ERRORS "treat compiler warnings in sloshwing's own targets as errors" OFF)
function(sloshwing_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                         $<$<BOOL:${SLOSHWING_WARNINGS_AS_ERRORS}>:-Werror>)
endfunction()
