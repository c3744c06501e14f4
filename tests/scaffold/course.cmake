# A course folder for the test of `new-sheet`: a copy of this repository's
# harness (which `kit` puts in the students' kit, and which must not be
# reached through links), and exercises/ and grading/ of its own for the new
# sheet. Run as cmake -DSOURCE=<repository> -DCOURSE=<folder> -P.
file(REMOVE_RECURSE ${COURSE})
file(MAKE_DIRECTORY ${COURSE}/exercises ${COURSE}/grading)
file(COPY ${SOURCE}/CMakeLists.txt ${SOURCE}/harness DESTINATION ${COURSE})
file(COPY ${SOURCE}/grading/ci ${SOURCE}/grading/kit DESTINATION ${COURSE}/grading)
