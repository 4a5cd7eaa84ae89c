# Renders SCENE with nacre-shot --json and checks the frame's culling: objects.total >= MIN_TOTAL and
# 0 < objects.visible < MAX_VISIBLE_PERCENT % of objects.total.
#   cmake -DSHOT=... -DSCENE=... -DOUTPUT=... -DMIN_TOTAL=N -DMAX_VISIBLE_PERCENT=P -P RunCullCount.cmake
# The output folder may not exist yet in a fresh build tree (nacre-shot never creates folders).
get_filename_component(output_folder "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${output_folder}")
execute_process(COMMAND "${SHOT}" "${SCENE}" -o "${OUTPUT}" --size 400x300 --json
    OUTPUT_VARIABLE report ERROR_VARIABLE errors RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "nacre-shot failed (${status}):\n${errors}")
endif()
string(JSON total GET "${report}" objects total)
string(JSON visible GET "${report}" objects visible)
string(JSON cull GET "${report}" cull_ms)
math(EXPR percent_x100 "${visible} * 10000 / ${total}")
message(STATUS "objects: ${visible} visible of ${total} (${percent_x100}/100 %), cull ${cull} ms")
if(total LESS MIN_TOTAL)
    message(FATAL_ERROR "the scene has ${total} objects, fewer than ${MIN_TOTAL}")
endif()
if(visible EQUAL 0)
    message(FATAL_ERROR "culling kept no object: the camera sees the scene")
endif()
math(EXPR limit "${total} * ${MAX_VISIBLE_PERCENT} / 100")
if(NOT visible LESS limit)
    message(FATAL_ERROR "culling kept ${visible} of ${total} objects, not below ${MAX_VISIBLE_PERCENT}% (${limit})")
endif()
