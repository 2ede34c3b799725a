# Tools on top of the libraries (vksim-trace, vksim-run) are added here when their issue comes;
# they reach the executors only through public interfaces and the observer seam.
