# 001 Fig. 15 with each pulley fraction: the torsion an LR or MR stimulation elicits against the start's elevation.
# Reads DIR/st-wrap, DIR/st-p0, DIR/st-p0.25, DIR/st-p0.5 (`eyeplant experiment stimulation-lr-mr --config ... --out ...`,
# docs/experiments.md "Pulleys and the half-angle rule"); writes pulleys_fig15.png beside this script.
# gnuplot -e "dir='/tmp'" docs/figures/pulleys_fig15.gp
if (!exists("dir")) dir = "."
here = system("dirname " . ARG0)
set terminal pngcairo size 900,420 font ",10"
set output here . "/pulleys_fig15.png"
set multiplot layout 1,2 title "LR / MR stimulation, wrapped plant, recti through pulleys moving by F of the eye's rotation (001 Fig. 15)"
runs = "st-wrap st-p0 st-p0.25 st-p0.5"
names = "'no pulleys' 'F = 0' 'F = 0.25' 'F = 0.5'"
set xlabel "initial r_y (rad/2)"
set ylabel "torsion change {/Symbol D}r_x (rad/2)"
set key top left
set yrange [-0.07:0.07]
do for [m = 2:3] {
  set title (m == 2 ? "LR" : "MR")
  seeds = (m == 2 ? 0.16 : -0.23)
  plot for [i = 1:4] dir . "/" . word(runs, i) . "/figures/delta_rx.dat" using 1:m with linespoints pt 7 ps 0.6 title word(names, i), \
       seeds * x with lines dt 2 lc rgb "black" title "the seeds' slope", 0 with lines lc rgb "gray" title "Listing's law"
}
unset multiplot
