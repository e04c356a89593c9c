# ctest: installs this build into a fresh prefix, then configures, builds and runs one
# external project against it. -D arguments: BUILD_DIR, SOURCE (the project), WORK (a
# scratch folder), RUN (the program and its arguments, ;-separated, relative to the
# project's build folder).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/Step.cmake)
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix)
step(${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release)
step(${CMAKE_COMMAND} --build ${WORK}/build)
list(GET RUN 0 program)
list(REMOVE_AT RUN 0)
step(${WORK}/build/${program} ${RUN})
