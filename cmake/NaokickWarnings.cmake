# Warnings on for every naokick target; the tree is kept warning-free.
function(naokick_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         -Wnon-virtual-dtor -Wold-style-cast -Wconversion -Wno-sign-conversion)
endfunction()
