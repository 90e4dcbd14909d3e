/* Writes the Fig. 3 and Fig. 4 cases as CSV files into the folder given as
 * argv[1] (fig3_abfcu.csv, fig4_mmv.csv) for gnuplot (test_act_plots.sh). */
#include "act_cases.h"

#include <stdio.h>

static act_trace_t tr70, tr140, tr4;

static int write_fig3(const char *dir)
{
    char path[512];
    snprintf(path, sizeof path, "%s/fig3_abfcu.csv", dir);
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        return -1;
    }
    fprintf(f, "t_s,dem_mm,x70_mm,x140_mm,wf70_kgps,wf140_kgps,i70_ma,i140_ma\n");
    for (int k = 0; k < tr140.n; k++) {
        fprintf(f, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f\n", tr140.t_s[k], tr140.dem_m[k] * 1e3,
                tr70.x_m[k] * 1e3, tr140.x_m[k] * 1e3, tr70.wf_kgps[k], tr140.wf_kgps[k],
                tr70.i_ma[k], tr140.i_ma[k]);
    }
    return fclose(f);
}

static int write_fig4(const char *dir)
{
    char path[512];
    snprintf(path, sizeof path, "%s/fig4_mmv.csv", dir);
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        return -1;
    }
    fprintf(f, "t_s,dem_mm,x_mm,err_mm,wf_kgps,i_ma\n");
    for (int k = 0; k < tr4.n; k++) {
        fprintf(f, "%.6f,%.6f,%.6f,%.6f,%.6f,%.4f\n", tr4.t_s[k], tr4.dem_m[k] * 1e3,
                tr4.x_m[k] * 1e3, (tr4.x_m[k] - tr4.dem_m[k]) * 1e3, tr4.wf_kgps[k], tr4.i_ma[k]);
    }
    return fclose(f);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
        return 2;
    }
    if (act_case_fig3(2, &tr70) || act_case_fig3(1, &tr140) || act_case_fig4(&tr4)) {
        fprintf(stderr, "act_plots: a case failed to run\n");
        return 1;
    }
    if (write_fig3(argv[1]) || write_fig4(argv[1])) {
        return 1;
    }
    return 0;
}
