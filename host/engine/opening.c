#include "engine/opening.h"

#include "chuteperf/physics.h"

void opening_ck_closed_forms(double j, double cx, double a, double ck[3])
{
    ck[0] = cx;
    ck[1] = cx * chute_pflanz_x(j, a);
    ck[2] = chute_ludtke_ck(j, a, cx);
}
