# Warnings on, and clean: every Nacre target links nacre_warnings.
add_library(nacre_warnings INTERFACE)
target_compile_options(nacre_warnings INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
        -Wunused -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough -Wformat=2>)
if(NACRE_WERROR)
    target_compile_options(nacre_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
