set terminal pngcairo size 900,560 font 'DejaVu Sans,11'
set xtics ("6x6" 0, "10x10" 1, "20x20" 2, "40x40" 3)
set output 'fig6-flock-accuracy.png'
set title 'Fig. 6: flock identification accuracy (Eq. 1) per workspace'
set xlabel 'workspace (cells)'
set ylabel 'flock accuracy (%)'
unset logscale y
set key outside right
set grid ytics
set offsets 0.3, 0.3, 0, 0
plot 'fig6.dat' index 0 using ($1+-0.3):3:4 with yerrorlines title 'grid', 'fig6.dat' index 1 using ($1+-0.15):3:4 with yerrorlines title 'exact', 'fig6.dat' index 2 using ($1+0):3:4 with yerrorlines title 'compact-area', 'fig6.dat' index 3 using ($1+0.15):3:4 with yerrorlines title 'flock-blobs', 'fig6.dat' index 4 using ($1+0.3):3:4 with yerrorlines title 'perceived-centre'
set xtics ("6x6" 0, "10x10" 1, "20x20" 2, "40x40" 3)
set output 'fig7-member-accuracy.png'
set title 'Fig. 7: member accuracy (Eq. 2) per workspace'
set xlabel 'workspace (cells)'
set ylabel 'member accuracy (%)'
unset logscale y
set key outside right
set grid ytics
set offsets 0.3, 0.3, 0, 0
plot 'fig7.dat' index 0 using ($1+-0.3):3:4 with yerrorlines title 'grid', 'fig7.dat' index 1 using ($1+-0.15):3:4 with yerrorlines title 'exact', 'fig7.dat' index 2 using ($1+0):3:4 with yerrorlines title 'compact-area', 'fig7.dat' index 3 using ($1+0.15):3:4 with yerrorlines title 'flock-blobs', 'fig7.dat' index 4 using ($1+0.3):3:4 with yerrorlines title 'perceived-centre'
set xtics ("6x6" 0, "10x10" 1, "20x20" 2, "40x40" 3)
set output 'fig8-time.png'
set title 'Fig. 8: time per labelling call per workspace'
set xlabel 'workspace (cells)'
set ylabel 'time per call (us, log scale)'
set logscale y
set key outside right
set grid ytics
set offsets 0.3, 0.3, 0, 0
plot 'fig8.dat' index 0 using ($1+-0.3):3:4 with yerrorlines title 'grid', 'fig8.dat' index 1 using ($1+-0.15):3:4 with yerrorlines title 'exact', 'fig8.dat' index 2 using ($1+0):3:4 with yerrorlines title 'compact-area', 'fig8.dat' index 3 using ($1+0.15):3:4 with yerrorlines title 'flock-blobs', 'fig8.dat' index 4 using ($1+0.3):3:4 with yerrorlines title 'perceived-centre'
set output 'fig9-with-without-simulation.png'
set title 'Fig. 9: flock identification with and without simulation'
unset logscale y
set xlabel ''
set ylabel 'flock identification (%)'
set yrange [0:*]
set style fill solid 0.6 border -1
set boxwidth 0.5
set offsets 0.5, 0.5, 0, 0
unset key
set xtics autofreq
plot 'fig9.dat' using 1:3:xtic(2) with boxes, '' using 1:3:4 with yerrorbars lc rgb 'black'
