# Tools on top of the libraries: vksim-run (one compute shader with the trace library's
# reports). They reach the executors only through public interfaces and the observer seam.
add_subdirectory(run)
