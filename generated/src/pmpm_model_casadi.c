/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) pmpm_model__ ## ID
#endif

#include "pmpm_config.h"

#ifndef casadi_real
#define casadi_real pmpm_real
#endif

#ifndef casadi_int
#define casadi_int int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f12 CASADI_PREFIX(f12)
#define casadi_f13 CASADI_PREFIX(f13)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s11 CASADI_PREFIX(s11)
#define casadi_s12 CASADI_PREFIX(s12)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

static casadi_real casadi_sq(casadi_real x) { return x*x;}

static casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return pmpm_fmax(x, y);
#endif
}

static casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return pmpm_fmin(x, y);
#endif
}

static casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return pmpm_fabs(x);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void pmpm_model__casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int pmpm_model__casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int pmpm_model__casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {3, 1, 1};
static const casadi_int casadi_s1[3] = {3, 3, 1};
static const casadi_int casadi_s2[3] = {9, 1, 1};
static const casadi_int casadi_s3[3] = {3, 9, 1};
static const casadi_int casadi_s4[3] = {5, 1, 1};
static const casadi_int casadi_s5[3] = {2, 1, 1};
static const casadi_int casadi_s6[3] = {35, 1, 1};
static const casadi_int casadi_s7[3] = {3, 5, 1};
static const casadi_int casadi_s8[3] = {2, 5, 1};
static const casadi_int casadi_s9[3] = {1, 1, 1};
static const casadi_int casadi_s10[3] = {19, 1, 1};
static const casadi_int casadi_s11[3] = {6, 1, 1};
static const casadi_int casadi_s12[3] = {23, 1, 1};

/* pmpm_kinematics:(theta[3])->(x_m[3],J_p[3x3],J[3x3],G[3x3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26;
  a00=PMPM_R(3.5999999999999999e-01);
  a01=PMPM_R(6.6000000000000003e-01);
  a02=PMPM_R(1.0000000000000001e-01);
  a03=arg[0][1];
  casadi_real pmpm_sc0; PMPM_SINCOS(a03, pmpm_sc0, a04);
  a05=arg[0][0];
  casadi_real pmpm_sc1; PMPM_SINCOS(a05, a06, pmpm_sc1);
  a07=(a04*a06);
  a08=(a02*a07);
  a09=PMPM_R(6.1232339957367663e-18);
  a03=pmpm_sc0;
  a10=(a09*a03);
  a08=(a08-a10);
  a10=(a01*a08);
  a11=PMPM_R(1.2890000000000001e-01);
  a10=(a10+a11);
  a12=-PMPM_R(2.0000000000000001e-01);
  a13=arg[0][2];
  casadi_real pmpm_sc2; PMPM_SINCOS(a13, pmpm_sc2, a14);
  a05=pmpm_sc1;
  a15=(a14*a05);
  a06=(a06*a03);
  a13=pmpm_sc2;
  a16=(a06*a13);
  a15=(a15+a16);
  a16=(a02*a15);
  a17=(a04*a13);
  a18=(a09*a17);
  a16=(a16+a18);
  a12=(a12*a16);
  a10=(a10+a12);
  a12=-PMPM_R(1.2246467991473533e-17);
  a06=(a06*a14);
  a05=(a05*a13);
  a06=(a06-a05);
  a05=(a02*a06);
  a04=(a04*a14);
  a18=(a09*a04);
  a05=(a05+a18);
  a12=(a12*a05);
  a10=(a10+a12);
  a10=pmpm_sqrt(a10);
  a12=(a00-a10);
  res[0][0]=a12;
  a12=PMPM_R(1.0000000000000003e-01);
  a18=-PMPM_R(5.0000000000000017e-02);
  a19=(a18*a15);
  a20=-PMPM_R(8.6602540378443865e-02);
  a21=(a20*a17);
  a19=(a19+a21);
  a12=(a12*a19);
  a12=(a12+a11);
  a21=PMPM_R(1.7320508075688773e-01);
  a22=(a18*a06);
  a23=(a20*a04);
  a22=(a22+a23);
  a21=(a21*a22);
  a12=(a12+a21);
  a21=(a18*a07);
  a23=(a20*a03);
  a21=(a21-a23);
  a23=(a01*a21);
  a12=(a12+a23);
  a12=pmpm_sqrt(a12);
  a23=(a00-a12);
  res[0][1]=a23;
  a23=PMPM_R(1.0000000000000009e-01);
  a24=-PMPM_R(5.0000000000000044e-02);
  a15=(a24*a15);
  a25=PMPM_R(8.6602540378443837e-02);
  a26=(a25*a17);
  a15=(a15+a26);
  a23=(a23*a15);
  a23=(a23+a11);
  a07=(a24*a07);
  a11=(a25*a03);
  a07=(a07-a11);
  a01=(a01*a07);
  a23=(a23+a01);
  a01=-PMPM_R(1.7320508075688767e-01);
  a06=(a24*a06);
  a11=(a25*a04);
  a06=(a06+a11);
  a01=(a01*a06);
  a23=(a23+a01);
  a23=pmpm_sqrt(a23);
  a00=(a00-a23);
  res[0][2]=a00;
  a00=-PMPM_R(1.0000000000000001e-01);
  a00=(a00*a08);
  a01=-PMPM_R(3.3000000000000002e-01);
  a11=(a01*a16);
  a00=(a00+a11);
  a00=(a00/a10);
  a11=(a00*a04);
  a09=(a09*a08);
  a08=PMPM_R(3.3000000000000002e-01);
  a26=(a08*a05);
  a09=(a09+a26);
  a09=(a09/a10);
  a26=(a09*a17);
  a11=(a11+a26);
  a02=(a02*a05);
  a05=-PMPM_R(6.1232339957367663e-18);
  a05=(a05*a16);
  a02=(a02+a05);
  a02=(a02/a10);
  a10=(a02*a03);
  a11=(a11-a10);
  res[1][0]=a11;
  a11=PMPM_R(5.0000000000000017e-02);
  a11=(a11*a21);
  a10=(a01*a19);
  a11=(a11+a10);
  a11=(a11/a12);
  a10=(a11*a04);
  a05=(a08*a22);
  a20=(a20*a21);
  a05=(a05+a20);
  a05=(a05/a12);
  a20=(a05*a17);
  a10=(a10+a20);
  a20=PMPM_R(8.6602540378443865e-02);
  a20=(a20*a19);
  a18=(a18*a22);
  a20=(a20+a18);
  a20=(a20/a12);
  a12=(a20*a03);
  a10=(a10-a12);
  res[1][1]=a10;
  a10=PMPM_R(5.0000000000000044e-02);
  a10=(a10*a07);
  a01=(a01*a15);
  a10=(a10+a01);
  a10=(a10/a23);
  a01=(a10*a04);
  a25=(a25*a07);
  a08=(a08*a06);
  a25=(a25+a08);
  a25=(a25/a23);
  a08=(a25*a17);
  a01=(a01+a08);
  a08=-PMPM_R(8.6602540378443837e-02);
  a08=(a08*a15);
  a24=(a24*a06);
  a08=(a08+a24);
  a08=(a08/a23);
  a23=(a08*a03);
  a01=(a01-a23);
  res[1][2]=a01;
  a01=(a09*a14);
  a23=(a00*a13);
  a01=(a01-a23);
  res[1][3]=a01;
  a01=(a05*a14);
  a23=(a11*a13);
  a01=(a01-a23);
  res[1][4]=a01;
  a01=(a25*a14);
  a23=(a10*a13);
  a01=(a01-a23);
  res[1][5]=a01;
  res[1][6]=a02;
  res[1][7]=a20;
  res[1][8]=a08;
  res[2][0]=a00;
  res[2][1]=a11;
  res[2][2]=a10;
  res[2][3]=a09;
  res[2][4]=a05;
  res[2][5]=a25;
  res[2][6]=a02;
  res[2][7]=a20;
  res[2][8]=a08;
  res[3][0]=a04;
  res[3][1]=a17;
  a03=(-a03);
  res[3][2]=a03;
  a13=(-a13);
  res[3][3]=a13;
  res[3][4]=a14;
  a14=PMPM_R(0.);
  res[3][5]=a14;
  res[3][6]=a14;
  res[3][7]=a14;
  a14=PMPM_R(1.);
  res[3][8]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_kinematics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_kinematics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_kinematics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_kinematics_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_kinematics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_kinematics_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_kinematics_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_kinematics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_kinematics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_kinematics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_m";
    case 1: return "J_p";
    case 2: return "J";
    case 3: return "G";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_kinematics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_kinematics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_kinematics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_inertia:(theta[3])->(I_p[3x3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30;
  a00=PMPM_R(1.0000000000000001e-01);
  a01=-PMPM_R(1.0000000000000001e-01);
  a02=arg[0][1];
  casadi_real pmpm_sc3; PMPM_SINCOS(a02, pmpm_sc3, a03);
  a04=arg[0][0];
  casadi_real pmpm_sc4; PMPM_SINCOS(a04, a05, pmpm_sc4);
  a06=(a03*a05);
  a07=(a00*a06);
  a08=PMPM_R(6.1232339957367663e-18);
  a02=pmpm_sc3;
  a09=(a08*a02);
  a07=(a07-a09);
  a01=(a01*a07);
  a09=-PMPM_R(3.3000000000000002e-01);
  a10=arg[0][2];
  casadi_real pmpm_sc5; PMPM_SINCOS(a10, pmpm_sc5, a11);
  a04=pmpm_sc4;
  a12=(a11*a04);
  a13=(a05*a02);
  a10=pmpm_sc5;
  a14=(a13*a10);
  a12=(a12+a14);
  a14=(a00*a12);
  a15=(a03*a10);
  a16=(a08*a15);
  a14=(a14+a16);
  a16=(a09*a14);
  a01=(a01+a16);
  a16=PMPM_R(6.6000000000000003e-01);
  a17=(a16*a07);
  a18=PMPM_R(1.2890000000000001e-01);
  a17=(a17+a18);
  a19=-PMPM_R(2.0000000000000001e-01);
  a19=(a19*a14);
  a17=(a17+a19);
  a19=-PMPM_R(1.2246467991473533e-17);
  a13=(a13*a11);
  a20=(a04*a10);
  a13=(a13-a20);
  a20=(a00*a13);
  a21=(a03*a11);
  a22=(a08*a21);
  a20=(a20+a22);
  a19=(a19*a20);
  a17=(a17+a19);
  a17=pmpm_sqrt(a17);
  a01=(a01/a17);
  a19=(a01*a21);
  a08=(a08*a07);
  a07=PMPM_R(3.3000000000000002e-01);
  a22=(a07*a20);
  a08=(a08+a22);
  a08=(a08/a17);
  a22=(a08*a15);
  a19=(a19+a22);
  a20=(a00*a20);
  a22=-PMPM_R(6.1232339957367663e-18);
  a22=(a22*a14);
  a20=(a20+a22);
  a20=(a20/a17);
  a17=(a20*a02);
  a19=(a19-a17);
  a17=casadi_sq(a19);
  a17=(a00*a17);
  a22=PMPM_R(2.9999999999999999e-02);
  a17=(a17+a22);
  a14=PMPM_R(5.0000000000000017e-02);
  a23=-PMPM_R(5.0000000000000017e-02);
  a24=(a23*a06);
  a25=-PMPM_R(8.6602540378443865e-02);
  a26=(a25*a02);
  a24=(a24-a26);
  a14=(a14*a24);
  a26=(a23*a12);
  a27=(a25*a15);
  a26=(a26+a27);
  a27=(a09*a26);
  a14=(a14+a27);
  a27=PMPM_R(1.0000000000000003e-01);
  a27=(a27*a26);
  a27=(a27+a18);
  a28=PMPM_R(1.7320508075688773e-01);
  a29=(a23*a13);
  a30=(a25*a21);
  a29=(a29+a30);
  a28=(a28*a29);
  a27=(a27+a28);
  a28=(a16*a24);
  a27=(a27+a28);
  a27=pmpm_sqrt(a27);
  a14=(a14/a27);
  a28=(a14*a21);
  a30=(a07*a29);
  a25=(a25*a24);
  a30=(a30+a25);
  a30=(a30/a27);
  a25=(a30*a15);
  a28=(a28+a25);
  a25=PMPM_R(8.6602540378443865e-02);
  a25=(a25*a26);
  a23=(a23*a29);
  a25=(a25+a23);
  a25=(a25/a27);
  a27=(a25*a02);
  a28=(a28-a27);
  a27=casadi_sq(a28);
  a27=(a00*a27);
  a17=(a17+a27);
  a27=PMPM_R(5.0000000000000044e-02);
  a23=-PMPM_R(5.0000000000000044e-02);
  a29=(a23*a06);
  a26=PMPM_R(8.6602540378443837e-02);
  a24=(a26*a02);
  a29=(a29-a24);
  a27=(a27*a29);
  a12=(a23*a12);
  a24=(a26*a15);
  a12=(a12+a24);
  a09=(a09*a12);
  a27=(a27+a09);
  a09=PMPM_R(1.0000000000000009e-01);
  a09=(a09*a12);
  a09=(a09+a18);
  a16=(a16*a29);
  a09=(a09+a16);
  a16=-PMPM_R(1.7320508075688767e-01);
  a13=(a23*a13);
  a18=(a26*a21);
  a13=(a13+a18);
  a16=(a16*a13);
  a09=(a09+a16);
  a09=pmpm_sqrt(a09);
  a27=(a27/a09);
  a21=(a27*a21);
  a26=(a26*a29);
  a07=(a07*a13);
  a26=(a26+a07);
  a26=(a26/a09);
  a15=(a26*a15);
  a21=(a21+a15);
  a15=-PMPM_R(8.6602540378443837e-02);
  a15=(a15*a12);
  a23=(a23*a13);
  a15=(a15+a23);
  a15=(a15/a09);
  a09=(a15*a02);
  a21=(a21-a09);
  a09=casadi_sq(a21);
  a09=(a00*a09);
  a17=(a17+a09);
  res[0][0]=a17;
  a08=(a08*a11);
  a01=(a01*a10);
  a08=(a08-a01);
  a19=(a00*a19);
  a01=(a08*a19);
  a30=(a30*a11);
  a14=(a14*a10);
  a30=(a30-a14);
  a28=(a00*a28);
  a14=(a30*a28);
  a01=(a01+a14);
  a26=(a26*a11);
  a27=(a27*a10);
  a26=(a26-a27);
  a21=(a00*a21);
  a27=(a26*a21);
  a01=(a01+a27);
  res[0][1]=a01;
  a19=(a19*a20);
  a27=(a22*a02);
  a19=(a19-a27);
  a28=(a28*a25);
  a19=(a19+a28);
  a21=(a21*a15);
  a19=(a19+a21);
  res[0][2]=a19;
  res[0][3]=a01;
  a01=casadi_sq(a08);
  a01=(a00*a01);
  a21=casadi_sq(a04);
  a21=(a22*a21);
  a01=(a01+a21);
  a21=casadi_sq(a30);
  a21=(a00*a21);
  a01=(a01+a21);
  a21=casadi_sq(a26);
  a21=(a00*a21);
  a01=(a01+a21);
  a21=PMPM_R(2.0000000000000000e-02);
  a28=casadi_sq(a05);
  a28=(a21*a28);
  a01=(a01+a28);
  res[0][4]=a01;
  a01=(a00*a20);
  a08=(a08*a01);
  a01=(a22*a04);
  a01=(a01*a06);
  a08=(a08+a01);
  a01=(a00*a25);
  a30=(a30*a01);
  a08=(a08+a30);
  a30=(a00*a15);
  a26=(a26*a30);
  a08=(a08+a26);
  a05=(a21*a05);
  a03=(a03*a04);
  a05=(a05*a03);
  a08=(a08-a05);
  res[0][5]=a08;
  res[0][6]=a19;
  res[0][7]=a08;
  a20=casadi_sq(a20);
  a20=(a00*a20);
  a02=casadi_sq(a02);
  a02=(a22*a02);
  a06=casadi_sq(a06);
  a22=(a22*a06);
  a02=(a02+a22);
  a20=(a20+a02);
  a25=casadi_sq(a25);
  a25=(a00*a25);
  a20=(a20+a25);
  a15=casadi_sq(a15);
  a00=(a00*a15);
  a20=(a20+a00);
  a03=casadi_sq(a03);
  a21=(a21*a03);
  a20=(a20+a21);
  res[0][8]=a20;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_inertia(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_inertia_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_inertia_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_inertia_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_inertia_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_inertia_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_inertia_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_inertia_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_inertia_name_in(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_inertia_name_out(casadi_int i) {
  switch (i) {
    case 0: return "I_p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_inertia_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_inertia_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_inertia_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_inertia_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_muscle_force:(x_m[3],p[3])->(F_m[3],dF_dxm[3],dF_dp[3]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16;
  a00=PMPM_R(9.4144444444444453e+04);
  a01=arg[0][0];
  a02=casadi_sq(a01);
  a02=(a00*a02);
  a03=-PMPM_R(2.9500000000000000e+01);
  a02=(a02+a03);
  a04=-PMPM_R(10440.);
  a05=(a04*a01);
  a02=(a02+a05);
  a05=PMPM_R(4.2700000000000004e-03);
  a06=-PMPM_R(3.3333333333333335e+00);
  a07=(a06*a01);
  a08=PMPM_R(1.);
  a07=(a07+a08);
  a09=casadi_sq(a07);
  a09=(a05*a09);
  a10=-PMPM_R(1.6999999999999999e-03);
  a09=(a09+a10);
  a11=arg[1][0];
  a12=(a09*a11);
  a02=(a02+a12);
  res[0][0]=a02;
  a02=arg[0][1];
  a12=casadi_sq(a02);
  a12=(a00*a12);
  a12=(a12+a03);
  a13=(a04*a02);
  a12=(a12+a13);
  a13=(a06*a02);
  a13=(a13+a08);
  a14=casadi_sq(a13);
  a14=(a05*a14);
  a14=(a14+a10);
  a15=arg[1][1];
  a16=(a14*a15);
  a12=(a12+a16);
  res[0][1]=a12;
  a12=arg[0][2];
  a16=casadi_sq(a12);
  a00=(a00*a16);
  a00=(a00+a03);
  a03=(a04*a12);
  a00=(a00+a03);
  a06=(a06*a12);
  a06=(a06+a08);
  a08=casadi_sq(a06);
  a05=(a05*a08);
  a05=(a05+a10);
  a10=arg[1][2];
  a08=(a05*a10);
  a00=(a00+a08);
  res[0][2]=a00;
  a00=PMPM_R(1.8828888888888891e+05);
  a01=(a00*a01);
  a01=(a01+a04);
  a08=-PMPM_R(2.8466666666666671e-02);
  a07=(a08*a07);
  a07=(a07*a11);
  a01=(a01+a07);
  res[1][0]=a01;
  a02=(a00*a02);
  a02=(a02+a04);
  a13=(a08*a13);
  a13=(a13*a15);
  a02=(a02+a13);
  res[1][1]=a02;
  a00=(a00*a12);
  a00=(a00+a04);
  a08=(a08*a06);
  a08=(a08*a10);
  a00=(a00+a08);
  res[1][2]=a00;
  res[2][0]=a09;
  res[2][1]=a14;
  res[2][2]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_muscle_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_muscle_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_muscle_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_muscle_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_muscle_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_muscle_force_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_muscle_force_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_muscle_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_muscle_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x_m";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_muscle_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "F_m";
    case 1: return "dF_dxm";
    case 2: return "dF_dp";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_muscle_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_muscle_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_muscle_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_muscle_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_volume:(x_m[3])->(V[3],dV_dxm[3]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8;
  a0=PMPM_R(5.8802198075189657e-04);
  a1=-PMPM_R(3.3333333333333335e+00);
  a2=arg[0][0];
  a2=(a1*a2);
  a3=PMPM_R(1.);
  a2=(a2+a3);
  a4=(a0*a2);
  a5=-PMPM_R(8.3972065213075830e-01);
  a2=casadi_sq(a2);
  a6=(a5*a2);
  a6=(a6+a3);
  a4=(a4*a6);
  a6=PMPM_R(1.0000000000000001e-05);
  a4=(a4+a6);
  res[0][0]=a4;
  a4=arg[0][1];
  a4=(a1*a4);
  a4=(a4+a3);
  a7=(a0*a4);
  a4=casadi_sq(a4);
  a8=(a5*a4);
  a8=(a8+a3);
  a7=(a7*a8);
  a7=(a7+a6);
  res[0][1]=a7;
  a7=arg[0][2];
  a1=(a1*a7);
  a1=(a1+a3);
  a0=(a0*a1);
  a1=casadi_sq(a1);
  a5=(a5*a1);
  a5=(a5+a3);
  a0=(a0*a5);
  a0=(a0+a6);
  res[0][2]=a0;
  a0=PMPM_R(4.9377420114420289e-03);
  a2=(a0*a2);
  a6=-PMPM_R(1.9600732691729887e-03);
  a2=(a2+a6);
  res[1][0]=a2;
  a4=(a0*a4);
  a4=(a4+a6);
  res[1][1]=a4;
  a0=(a0*a1);
  a0=(a0+a6);
  res[1][2]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_volume(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_volume_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_volume_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_volume_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_volume_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_volume_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_volume_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_volume_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_volume_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x_m";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_volume_name_out(casadi_int i) {
  switch (i) {
    case 0: return "V";
    case 1: return "dV_dxm";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_volume_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_volume_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_volume_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_volume_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_flow_gain:(p[3])->(Kq_in[3],Kq_out[3]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=PMPM_R(4.1169409423049810e-06);
  a01=PMPM_R(1.0185803782271836e-01);
  a02=PMPM_R(1.);
  a03=PMPM_R(5.2828178771717416e-01);
  a04=PMPM_R(1.7202081451855674e-06);
  a05=PMPM_R(101325.);
  a06=arg[0][0];
  a06=(a05+a06);
  a07=(a04*a06);
  a07=casadi_fmax(a03,a07);
  a07=casadi_fmin(a02,a07);
  a08=PMPM_R(7.1428571428571430e-01);
  a09=pmpm_pow(a07,a08);
  a07=(a07/a09);
  a07=(a02-a07);
  a07=pmpm_sqrt(a07);
  a10=PMPM_R(1.5617376188860607e-01);
  a09=(a10*a09);
  a07=(a07*a09);
  a07=(a01*a07);
  a07=casadi_fmax(a00,a07);
  res[0][0]=a07;
  a07=arg[0][1];
  a07=(a05+a07);
  a09=(a04*a07);
  a09=casadi_fmax(a03,a09);
  a09=casadi_fmin(a02,a09);
  a11=pmpm_pow(a09,a08);
  a09=(a09/a11);
  a09=(a02-a09);
  a09=pmpm_sqrt(a09);
  a11=(a10*a11);
  a09=(a09*a11);
  a09=(a01*a09);
  a09=casadi_fmax(a00,a09);
  res[0][1]=a09;
  a09=arg[0][2];
  a09=(a05+a09);
  a04=(a04*a09);
  a04=casadi_fmax(a03,a04);
  a04=casadi_fmin(a02,a04);
  a11=pmpm_pow(a04,a08);
  a04=(a04/a11);
  a04=(a02-a04);
  a04=pmpm_sqrt(a04);
  a11=(a10*a11);
  a04=(a04*a11);
  a01=(a01*a04);
  a01=casadi_fmax(a00,a01);
  res[0][2]=a01;
  a01=PMPM_R(1.7521702631525972e-07);
  a04=(a05/a06);
  a04=casadi_fmax(a03,a04);
  a04=casadi_fmin(a02,a04);
  a11=pmpm_pow(a04,a08);
  a04=(a04/a11);
  a04=(a02-a04);
  a04=pmpm_sqrt(a04);
  a11=(a10*a11);
  a04=(a04*a11);
  a04=(a01*a04);
  a04=(a04*a06);
  a04=casadi_fmax(a00,a04);
  res[1][0]=a04;
  a04=(a05/a07);
  a04=casadi_fmax(a03,a04);
  a04=casadi_fmin(a02,a04);
  a06=pmpm_pow(a04,a08);
  a04=(a04/a06);
  a04=(a02-a04);
  a04=pmpm_sqrt(a04);
  a06=(a10*a06);
  a04=(a04*a06);
  a04=(a01*a04);
  a04=(a04*a07);
  a04=casadi_fmax(a00,a04);
  res[1][1]=a04;
  a05=(a05/a09);
  a03=casadi_fmax(a03,a05);
  a03=casadi_fmin(a02,a03);
  a08=pmpm_pow(a03,a08);
  a03=(a03/a08);
  a02=(a02-a03);
  a02=pmpm_sqrt(a02);
  a10=(a10*a08);
  a02=(a02*a10);
  a01=(a01*a02);
  a01=(a01*a09);
  a00=casadi_fmax(a00,a01);
  res[1][2]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_flow_gain(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_flow_gain_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_flow_gain_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_flow_gain_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_flow_gain_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_flow_gain_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_flow_gain_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_flow_gain_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_flow_gain_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_flow_gain_name_out(casadi_int i) {
  switch (i) {
    case 0: return "Kq_in";
    case 1: return "Kq_out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_flow_gain_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_flow_gain_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_flow_gain_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_flow_gain_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_pressure_rate:(theta[3],theta_dot[3],p[3],q_m[3],lambda_a[3],lambda_b[3])->(p_dot[3]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=PMPM_R(8.4134049999999988e+04);
  a01=arg[5][0];
  a01=(a00*a01);
  a02=arg[3][0];
  a01=(a01*a02);
  a02=-PMPM_R(1.0000000000000001e-01);
  a03=PMPM_R(1.0000000000000001e-01);
  a04=arg[0][1];
  casadi_real pmpm_sc6; PMPM_SINCOS(a04, pmpm_sc6, a05);
  a06=arg[0][0];
  casadi_real pmpm_sc7; PMPM_SINCOS(a06, a07, pmpm_sc7);
  a08=(a05*a07);
  a09=(a03*a08);
  a10=PMPM_R(6.1232339957367663e-18);
  a04=pmpm_sc6;
  a11=(a10*a04);
  a09=(a09-a11);
  a02=(a02*a09);
  a11=-PMPM_R(3.3000000000000002e-01);
  a12=arg[0][2];
  casadi_real pmpm_sc8; PMPM_SINCOS(a12, pmpm_sc8, a13);
  a06=pmpm_sc7;
  a14=(a13*a06);
  a07=(a07*a04);
  a12=pmpm_sc8;
  a15=(a07*a12);
  a14=(a14+a15);
  a15=(a03*a14);
  a16=(a05*a12);
  a17=(a10*a16);
  a15=(a15+a17);
  a17=(a11*a15);
  a02=(a02+a17);
  a17=PMPM_R(6.6000000000000003e-01);
  a18=(a17*a09);
  a19=PMPM_R(1.2890000000000001e-01);
  a18=(a18+a19);
  a20=-PMPM_R(2.0000000000000001e-01);
  a20=(a20*a15);
  a18=(a18+a20);
  a20=-PMPM_R(1.2246467991473533e-17);
  a07=(a07*a13);
  a06=(a06*a12);
  a07=(a07-a06);
  a06=(a03*a07);
  a05=(a05*a13);
  a21=(a10*a05);
  a06=(a06+a21);
  a20=(a20*a06);
  a18=(a18+a20);
  a18=pmpm_sqrt(a18);
  a02=(a02/a18);
  a20=(a02*a05);
  a10=(a10*a09);
  a09=PMPM_R(3.3000000000000002e-01);
  a21=(a09*a06);
  a10=(a10+a21);
  a10=(a10/a18);
  a21=(a10*a16);
  a20=(a20+a21);
  a03=(a03*a06);
  a06=-PMPM_R(6.1232339957367663e-18);
  a06=(a06*a15);
  a03=(a03+a06);
  a03=(a03/a18);
  a06=(a03*a04);
  a20=(a20-a06);
  a06=arg[1][0];
  a20=(a20*a06);
  a15=arg[1][2];
  a03=(a03*a15);
  a20=(a20+a03);
  a10=(a10*a13);
  a02=(a02*a12);
  a10=(a10-a02);
  a02=arg[1][1];
  a10=(a10*a02);
  a20=(a20+a10);
  a10=PMPM_R(4.9377420114420289e-03);
  a03=PMPM_R(1.);
  a21=PMPM_R(3.3333333333333335e+00);
  a22=PMPM_R(3.5999999999999999e-01);
  a18=(a22-a18);
  a18=(a21*a18);
  a18=(a03-a18);
  a23=casadi_sq(a18);
  a24=(a10*a23);
  a25=-PMPM_R(1.9600732691729887e-03);
  a24=(a24+a25);
  a20=(a20*a24);
  a24=arg[4][0];
  a20=(a20*a24);
  a24=PMPM_R(101325.);
  a26=arg[2][0];
  a26=(a24+a26);
  a20=(a20*a26);
  a01=(a01-a20);
  a20=PMPM_R(5.8802198075189657e-04);
  a18=(a20*a18);
  a26=-PMPM_R(8.3972065213075830e-01);
  a23=(a26*a23);
  a23=(a23+a03);
  a18=(a18*a23);
  a23=PMPM_R(1.0000000000000001e-05);
  a18=(a18+a23);
  a01=(a01/a18);
  res[0][0]=a01;
  a01=arg[5][1];
  a01=(a00*a01);
  a18=arg[3][1];
  a01=(a01*a18);
  a18=PMPM_R(5.0000000000000017e-02);
  a27=-PMPM_R(5.0000000000000017e-02);
  a28=(a27*a08);
  a29=-PMPM_R(8.6602540378443865e-02);
  a30=(a29*a04);
  a28=(a28-a30);
  a18=(a18*a28);
  a30=(a27*a14);
  a31=(a29*a16);
  a30=(a30+a31);
  a31=(a11*a30);
  a18=(a18+a31);
  a31=PMPM_R(1.0000000000000003e-01);
  a31=(a31*a30);
  a31=(a31+a19);
  a32=PMPM_R(1.7320508075688773e-01);
  a33=(a27*a07);
  a34=(a29*a05);
  a33=(a33+a34);
  a32=(a32*a33);
  a31=(a31+a32);
  a32=(a17*a28);
  a31=(a31+a32);
  a31=pmpm_sqrt(a31);
  a18=(a18/a31);
  a32=(a18*a05);
  a34=(a09*a33);
  a29=(a29*a28);
  a34=(a34+a29);
  a34=(a34/a31);
  a29=(a34*a16);
  a32=(a32+a29);
  a29=PMPM_R(8.6602540378443865e-02);
  a29=(a29*a30);
  a27=(a27*a33);
  a29=(a29+a27);
  a29=(a29/a31);
  a27=(a29*a04);
  a32=(a32-a27);
  a32=(a32*a06);
  a29=(a29*a15);
  a32=(a32+a29);
  a34=(a34*a13);
  a18=(a18*a12);
  a34=(a34-a18);
  a34=(a34*a02);
  a32=(a32+a34);
  a31=(a22-a31);
  a31=(a21*a31);
  a31=(a03-a31);
  a34=casadi_sq(a31);
  a18=(a10*a34);
  a18=(a18+a25);
  a32=(a32*a18);
  a18=arg[4][1];
  a32=(a32*a18);
  a18=arg[2][1];
  a18=(a24+a18);
  a32=(a32*a18);
  a01=(a01-a32);
  a31=(a20*a31);
  a34=(a26*a34);
  a34=(a34+a03);
  a31=(a31*a34);
  a31=(a31+a23);
  a01=(a01/a31);
  res[0][1]=a01;
  a01=arg[5][2];
  a00=(a00*a01);
  a01=arg[3][2];
  a00=(a00*a01);
  a01=PMPM_R(5.0000000000000044e-02);
  a31=-PMPM_R(5.0000000000000044e-02);
  a08=(a31*a08);
  a34=PMPM_R(8.6602540378443837e-02);
  a32=(a34*a04);
  a08=(a08-a32);
  a01=(a01*a08);
  a14=(a31*a14);
  a32=(a34*a16);
  a14=(a14+a32);
  a11=(a11*a14);
  a01=(a01+a11);
  a11=PMPM_R(1.0000000000000009e-01);
  a11=(a11*a14);
  a11=(a11+a19);
  a17=(a17*a08);
  a11=(a11+a17);
  a17=-PMPM_R(1.7320508075688767e-01);
  a07=(a31*a07);
  a19=(a34*a05);
  a07=(a07+a19);
  a17=(a17*a07);
  a11=(a11+a17);
  a11=pmpm_sqrt(a11);
  a01=(a01/a11);
  a05=(a01*a05);
  a34=(a34*a08);
  a09=(a09*a07);
  a34=(a34+a09);
  a34=(a34/a11);
  a16=(a34*a16);
  a05=(a05+a16);
  a16=-PMPM_R(8.6602540378443837e-02);
  a16=(a16*a14);
  a31=(a31*a07);
  a16=(a16+a31);
  a16=(a16/a11);
  a04=(a16*a04);
  a05=(a05-a04);
  a05=(a05*a06);
  a16=(a16*a15);
  a05=(a05+a16);
  a34=(a34*a13);
  a01=(a01*a12);
  a34=(a34-a01);
  a34=(a34*a02);
  a05=(a05+a34);
  a22=(a22-a11);
  a21=(a21*a22);
  a21=(a03-a21);
  a22=casadi_sq(a21);
  a10=(a10*a22);
  a10=(a10+a25);
  a05=(a05*a10);
  a10=arg[4][2];
  a05=(a05*a10);
  a10=arg[2][2];
  a24=(a24+a10);
  a05=(a05*a24);
  a00=(a00-a05);
  a20=(a20*a21);
  a26=(a26*a22);
  a26=(a26+a03);
  a20=(a20*a26);
  a20=(a20+a23);
  a00=(a00/a20);
  res[0][2]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_pressure_rate(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_pressure_rate_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_pressure_rate_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_pressure_rate_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_pressure_rate_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_pressure_rate_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_pressure_rate_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_pressure_rate_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_pressure_rate_name_in(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "theta_dot";
    case 2: return "p";
    case 3: return "q_m";
    case 4: return "lambda_a";
    case 5: return "lambda_b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_pressure_rate_name_out(casadi_int i) {
  switch (i) {
    case 0: return "p_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_pressure_rate_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_pressure_rate_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_pressure_rate_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_pressure_rate_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_actuator:(theta[3],theta_dot[3],p[3],q_m[3],beta_tau[9])->(x3[3],f_tau[3],g_tau[3x3],f_tau0[3],phi3T[3x9],T[3x3],Jp_dot[3x3]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89;
  a00=-PMPM_R(1.0000000000000001e-01);
  a01=PMPM_R(1.0000000000000001e-01);
  a02=arg[0][1];
  casadi_real pmpm_sc9; PMPM_SINCOS(a02, pmpm_sc9, a03);
  a04=arg[0][0];
  casadi_real pmpm_sc10; PMPM_SINCOS(a04, a05, pmpm_sc10);
  a06=(a03*a05);
  a07=(a01*a06);
  a08=PMPM_R(6.1232339957367663e-18);
  a02=pmpm_sc9;
  a09=(a08*a02);
  a07=(a07-a09);
  a09=(a00*a07);
  a10=-PMPM_R(3.3000000000000002e-01);
  a11=arg[0][2];
  casadi_real pmpm_sc11; PMPM_SINCOS(a11, pmpm_sc11, a12);
  a04=pmpm_sc10;
  a13=(a12*a04);
  a05=(a05*a02);
  a11=pmpm_sc11;
  a14=(a05*a11);
  a13=(a13+a14);
  a14=(a01*a13);
  a15=(a03*a11);
  a16=(a08*a15);
  a14=(a14+a16);
  a16=(a10*a14);
  a09=(a09+a16);
  a16=PMPM_R(6.6000000000000003e-01);
  a17=(a16*a07);
  a18=PMPM_R(1.2890000000000001e-01);
  a17=(a17+a18);
  a19=-PMPM_R(2.0000000000000001e-01);
  a19=(a19*a14);
  a17=(a17+a19);
  a19=-PMPM_R(1.2246467991473533e-17);
  a05=(a05*a12);
  a04=(a04*a11);
  a05=(a05-a04);
  a04=(a01*a05);
  a20=(a03*a12);
  a21=(a08*a20);
  a04=(a04+a21);
  a19=(a19*a04);
  a17=(a17+a19);
  a19=pmpm_sqrt(a17);
  a21=(a09/a19);
  a22=(a21*a20);
  a23=(a08*a07);
  a24=PMPM_R(3.3000000000000002e-01);
  a25=(a24*a04);
  a23=(a23+a25);
  a25=(a23/a19);
  a26=(a25*a15);
  a22=(a22+a26);
  a26=(a01*a04);
  a27=-PMPM_R(6.1232339957367663e-18);
  a28=(a27*a14);
  a26=(a26+a28);
  a28=(a26/a19);
  a29=(a28*a02);
  a22=(a22-a29);
  a29=PMPM_R(8473.);
  a30=PMPM_R(3.3333333333333335e+00);
  a31=PMPM_R(3.5999999999999999e-01);
  a32=(a31-a19);
  a33=(a30*a32);
  a34=casadi_sq(a33);
  a34=(a29*a34);
  a35=-PMPM_R(2.9500000000000000e+01);
  a34=(a34+a35);
  a36=-PMPM_R(10440.);
  a37=(a36*a32);
  a34=(a34+a37);
  a37=PMPM_R(4.2700000000000004e-03);
  a38=PMPM_R(1.);
  a33=(a38-a33);
  a39=casadi_sq(a33);
  a40=(a37*a39);
  a41=-PMPM_R(1.6999999999999999e-03);
  a40=(a40+a41);
  a42=arg[2][0];
  a43=(a40*a42);
  a34=(a34+a43);
  a43=(a22*a34);
  a44=PMPM_R(5.0000000000000017e-02);
  a45=-PMPM_R(5.0000000000000017e-02);
  a46=(a45*a06);
  a47=-PMPM_R(8.6602540378443865e-02);
  a48=(a47*a02);
  a46=(a46-a48);
  a48=(a44*a46);
  a49=(a45*a13);
  a50=(a47*a15);
  a49=(a49+a50);
  a50=(a10*a49);
  a48=(a48+a50);
  a50=PMPM_R(1.0000000000000003e-01);
  a50=(a50*a49);
  a50=(a50+a18);
  a51=PMPM_R(1.7320508075688773e-01);
  a52=(a45*a05);
  a53=(a47*a20);
  a52=(a52+a53);
  a51=(a51*a52);
  a50=(a50+a51);
  a51=(a16*a46);
  a50=(a50+a51);
  a51=pmpm_sqrt(a50);
  a53=(a48/a51);
  a54=(a53*a20);
  a55=(a24*a52);
  a56=(a47*a46);
  a55=(a55+a56);
  a56=(a55/a51);
  a57=(a56*a15);
  a54=(a54+a57);
  a57=PMPM_R(8.6602540378443865e-02);
  a58=(a57*a49);
  a59=(a45*a52);
  a58=(a58+a59);
  a59=(a58/a51);
  a60=(a59*a02);
  a54=(a54-a60);
  a60=(a31-a51);
  a61=(a30*a60);
  a62=casadi_sq(a61);
  a62=(a29*a62);
  a62=(a62+a35);
  a63=(a36*a60);
  a62=(a62+a63);
  a61=(a38-a61);
  a63=casadi_sq(a61);
  a64=(a37*a63);
  a64=(a64+a41);
  a65=arg[2][1];
  a66=(a64*a65);
  a62=(a62+a66);
  a66=(a54*a62);
  a43=(a43+a66);
  a66=PMPM_R(5.0000000000000044e-02);
  a67=-PMPM_R(5.0000000000000044e-02);
  a06=(a67*a06);
  a68=PMPM_R(8.6602540378443837e-02);
  a69=(a68*a02);
  a06=(a06-a69);
  a69=(a66*a06);
  a13=(a67*a13);
  a70=(a68*a15);
  a13=(a13+a70);
  a10=(a10*a13);
  a69=(a69+a10);
  a10=PMPM_R(1.0000000000000009e-01);
  a10=(a10*a13);
  a10=(a10+a18);
  a16=(a16*a06);
  a10=(a10+a16);
  a16=-PMPM_R(1.7320508075688767e-01);
  a05=(a67*a05);
  a18=(a68*a20);
  a05=(a05+a18);
  a16=(a16*a05);
  a10=(a10+a16);
  a16=pmpm_sqrt(a10);
  a18=(a69/a16);
  a70=(a18*a20);
  a71=(a68*a06);
  a72=(a24*a05);
  a71=(a71+a72);
  a72=(a71/a16);
  a73=(a72*a15);
  a70=(a70+a73);
  a73=-PMPM_R(8.6602540378443837e-02);
  a74=(a73*a13);
  a75=(a67*a05);
  a74=(a74+a75);
  a75=(a74/a16);
  a76=(a75*a02);
  a70=(a70-a76);
  a31=(a31-a16);
  a30=(a30*a31);
  a76=casadi_sq(a30);
  a29=(a29*a76);
  a29=(a29+a35);
  a35=(a36*a31);
  a29=(a29+a35);
  a30=(a38-a30);
  a35=casadi_sq(a30);
  a37=(a37*a35);
  a37=(a37+a41);
  a41=arg[2][2];
  a76=(a37*a41);
  a29=(a29+a76);
  a76=(a70*a29);
  a43=(a43+a76);
  res[0][0]=a43;
  a43=(a25*a12);
  a76=(a21*a11);
  a43=(a43-a76);
  a76=(a43*a34);
  a77=(a56*a12);
  a78=(a53*a11);
  a77=(a77-a78);
  a78=(a77*a62);
  a76=(a76+a78);
  a78=(a72*a12);
  a79=(a18*a11);
  a78=(a78-a79);
  a79=(a78*a29);
  a76=(a76+a79);
  res[0][1]=a76;
  a76=PMPM_R(3.3333333333333331e-01);
  a79=(a76*a34);
  a80=(a76*a62);
  a79=(a79+a80);
  a80=(a76*a29);
  a79=(a79+a80);
  res[0][2]=a79;
  a79=arg[1][0];
  a80=(a20*a79);
  a81=arg[1][1];
  a82=(a11*a81);
  a80=(a80-a82);
  a82=(a14*a80);
  a83=(a15*a79);
  a84=(a12*a81);
  a83=(a83+a84);
  a84=(a04*a83);
  a82=(a82-a84);
  a84=(a82/a19);
  a85=(a00*a84);
  a86=(a24/a19);
  a82=(a82*a86);
  a00=(a00/a19);
  a87=arg[1][2];
  a88=(a02*a79);
  a88=(a87-a88);
  a04=(a04*a88);
  a89=(a07*a80);
  a04=(a04-a89);
  a00=(a00*a04);
  a82=(a82+a00);
  a00=(a27/a19);
  a07=(a07*a83);
  a14=(a14*a88);
  a07=(a07-a14);
  a00=(a00*a07);
  a82=(a82+a00);
  a82=(a82/a17);
  a09=(a82*a09);
  a85=(a85-a09);
  a09=(a86*a04);
  a85=(a85-a09);
  a09=(a85*a20);
  a08=(a08*a84);
  a23=(a82*a23);
  a08=(a08-a23);
  a86=(a86*a07);
  a08=(a08+a86);
  a86=(a08*a15);
  a09=(a09+a86);
  a01=(a01*a07);
  a01=(a01/a19);
  a82=(a82*a26);
  a01=(a01-a82);
  a27=(a27*a04);
  a27=(a27/a19);
  a01=(a01+a27);
  a27=(a01*a02);
  a09=(a09-a27);
  a27=(a02*a81);
  a19=(a27*a12);
  a04=(a15*a87);
  a19=(a19+a04);
  a04=(a21*a19);
  a09=(a09-a04);
  a04=(a20*a87);
  a27=(a27*a11);
  a04=(a04-a27);
  a27=(a25*a04);
  a09=(a09+a27);
  a03=(a03*a81);
  a27=(a28*a03);
  a09=(a09-a27);
  a27=(a09*a34);
  a82=(a49*a80);
  a26=(a52*a83);
  a82=(a82-a26);
  a26=(a82/a51);
  a07=(a44*a26);
  a44=(a44/a51);
  a52=(a52*a88);
  a86=(a46*a80);
  a52=(a52-a86);
  a44=(a44*a52);
  a86=(a57/a51);
  a46=(a46*a83);
  a49=(a49*a88);
  a46=(a46-a49);
  a86=(a86*a46);
  a44=(a44+a86);
  a86=(a24/a51);
  a82=(a82*a86);
  a44=(a44+a82);
  a44=(a44/a50);
  a48=(a44*a48);
  a07=(a07-a48);
  a48=(a86*a52);
  a07=(a07-a48);
  a48=(a07*a20);
  a47=(a47*a26);
  a55=(a44*a55);
  a47=(a47-a55);
  a86=(a86*a46);
  a47=(a47+a86);
  a86=(a47*a15);
  a48=(a48+a86);
  a57=(a57*a52);
  a57=(a57/a51);
  a44=(a44*a58);
  a57=(a57-a44);
  a45=(a45*a46);
  a45=(a45/a51);
  a57=(a57+a45);
  a45=(a57*a02);
  a48=(a48-a45);
  a45=(a53*a19);
  a48=(a48-a45);
  a45=(a56*a04);
  a48=(a48+a45);
  a45=(a59*a03);
  a48=(a48-a45);
  a45=(a48*a62);
  a27=(a27+a45);
  a45=(a13*a80);
  a51=(a05*a83);
  a45=(a45-a51);
  a51=(a45/a16);
  a46=(a66*a51);
  a66=(a66/a16);
  a05=(a05*a88);
  a80=(a06*a80);
  a05=(a05-a80);
  a66=(a66*a05);
  a24=(a24/a16);
  a45=(a45*a24);
  a66=(a66+a45);
  a45=(a73/a16);
  a06=(a06*a83);
  a13=(a13*a88);
  a06=(a06-a13);
  a45=(a45*a06);
  a66=(a66+a45);
  a66=(a66/a10);
  a69=(a66*a69);
  a46=(a46-a69);
  a69=(a24*a05);
  a46=(a46-a69);
  a20=(a46*a20);
  a68=(a68*a51);
  a71=(a66*a71);
  a68=(a68-a71);
  a24=(a24*a06);
  a68=(a68+a24);
  a15=(a68*a15);
  a20=(a20+a15);
  a73=(a73*a05);
  a73=(a73/a16);
  a66=(a66*a74);
  a73=(a73-a66);
  a67=(a67*a06);
  a67=(a67/a16);
  a73=(a73+a67);
  a02=(a73*a02);
  a20=(a20-a02);
  a19=(a18*a19);
  a20=(a20-a19);
  a04=(a72*a04);
  a20=(a20+a04);
  a03=(a75*a03);
  a20=(a20-a03);
  a03=(a20*a29);
  a27=(a27+a03);
  a03=(a22*a79);
  a28=(a28*a87);
  a03=(a03+a28);
  a28=(a43*a81);
  a03=(a03+a28);
  a28=PMPM_R(1.8828888888888891e+05);
  a32=(a28*a32);
  a32=(a32+a36);
  a04=-PMPM_R(2.8466666666666671e-02);
  a19=(a04*a33);
  a19=(a19*a42);
  a32=(a32+a19);
  a32=(a03*a32);
  a19=(a32*a22);
  a27=(a27+a19);
  a19=(a54*a79);
  a59=(a59*a87);
  a19=(a19+a59);
  a59=(a77*a81);
  a19=(a19+a59);
  a60=(a28*a60);
  a60=(a60+a36);
  a59=(a04*a61);
  a59=(a59*a65);
  a60=(a60+a59);
  a60=(a19*a60);
  a59=(a60*a54);
  a27=(a27+a59);
  a79=(a70*a79);
  a75=(a75*a87);
  a79=(a79+a75);
  a81=(a78*a81);
  a79=(a79+a81);
  a28=(a28*a31);
  a28=(a28+a36);
  a04=(a04*a30);
  a04=(a04*a41);
  a28=(a28+a04);
  a28=(a79*a28);
  a04=(a28*a70);
  a27=(a27+a04);
  a04=PMPM_R(4.9377420114420289e-03);
  a36=(a04*a39);
  a31=-PMPM_R(1.9600732691729887e-03);
  a36=(a36+a31);
  a03=(a03*a36);
  a36=PMPM_R(5.8802198075189657e-04);
  a33=(a36*a33);
  a81=-PMPM_R(8.3972065213075830e-01);
  a39=(a81*a39);
  a39=(a39+a38);
  a33=(a33*a39);
  a39=PMPM_R(1.0000000000000001e-05);
  a33=(a33+a39);
  a03=(a03/a33);
  a75=PMPM_R(101325.);
  a42=(a75+a42);
  a03=(a03*a42);
  a03=(a03*a40);
  a42=(a03*a22);
  a59=arg[4][0];
  a02=(a42*a59);
  a02=(a27-a02);
  a67=(a04*a63);
  a67=(a67+a31);
  a19=(a19*a67);
  a61=(a36*a61);
  a63=(a81*a63);
  a63=(a63+a38);
  a61=(a61*a63);
  a61=(a61+a39);
  a19=(a19/a61);
  a65=(a75+a65);
  a19=(a19*a65);
  a19=(a19*a64);
  a65=(a19*a54);
  a63=arg[4][1];
  a67=(a65*a63);
  a02=(a02-a67);
  a04=(a04*a35);
  a04=(a04+a31);
  a79=(a79*a04);
  a36=(a36*a30);
  a81=(a81*a35);
  a81=(a81+a38);
  a36=(a36*a81);
  a36=(a36+a39);
  a79=(a79/a36);
  a75=(a75+a41);
  a79=(a79*a75);
  a79=(a79*a37);
  a75=(a79*a70);
  a41=arg[4][2];
  a39=(a75*a41);
  a02=(a02-a39);
  res[1][0]=a02;
  a08=(a08*a12);
  a85=(a85*a11);
  a08=(a08-a85);
  a85=(a12*a87);
  a21=(a21*a85);
  a08=(a08-a21);
  a87=(a11*a87);
  a25=(a25*a87);
  a08=(a08-a25);
  a34=(a08*a34);
  a47=(a47*a12);
  a07=(a07*a11);
  a47=(a47-a07);
  a53=(a53*a85);
  a47=(a47-a53);
  a56=(a56*a87);
  a47=(a47-a56);
  a62=(a47*a62);
  a34=(a34+a62);
  a68=(a68*a12);
  a46=(a46*a11);
  a68=(a68-a46);
  a18=(a18*a85);
  a68=(a68-a18);
  a72=(a72*a87);
  a68=(a68-a72);
  a29=(a68*a29);
  a34=(a34+a29);
  a29=(a32*a43);
  a34=(a34+a29);
  a29=(a60*a77);
  a34=(a34+a29);
  a29=(a28*a78);
  a34=(a34+a29);
  a29=(a03*a43);
  a72=(a29*a59);
  a72=(a34-a72);
  a87=(a19*a77);
  a18=(a87*a63);
  a72=(a72-a18);
  a18=(a79*a78);
  a85=(a18*a41);
  a72=(a72-a85);
  res[1][1]=a72;
  a32=(a76*a32);
  a60=(a76*a60);
  a32=(a32+a60);
  a28=(a76*a28);
  a32=(a32+a28);
  a28=-PMPM_R(3.3333333333333331e-01);
  a03=(a28*a03);
  a59=(a03*a59);
  a59=(a32+a59);
  a19=(a28*a19);
  a63=(a19*a63);
  a59=(a59+a63);
  a28=(a28*a79);
  a41=(a28*a41);
  a59=(a59+a41);
  res[1][2]=a59;
  a59=PMPM_R(8.4134049999999988e+04);
  a33=(a59/a33);
  a33=(a33*a40);
  a40=arg[4][3];
  a40=(a33*a40);
  a41=(a22*a40);
  res[2][0]=a41;
  a41=(a43*a40);
  res[2][1]=a41;
  a40=(a76*a40);
  res[2][2]=a40;
  a61=(a59/a61);
  a61=(a61*a64);
  a64=arg[4][4];
  a64=(a61*a64);
  a40=(a54*a64);
  res[2][3]=a40;
  a40=(a77*a64);
  res[2][4]=a40;
  a64=(a76*a64);
  res[2][5]=a64;
  a59=(a59/a36);
  a59=(a59*a37);
  a37=arg[4][5];
  a37=(a59*a37);
  a36=(a70*a37);
  res[2][6]=a36;
  a36=(a78*a37);
  res[2][7]=a36;
  a37=(a76*a37);
  res[2][8]=a37;
  res[3][0]=a27;
  res[3][1]=a34;
  res[3][2]=a32;
  a42=(-a42);
  res[4][0]=a42;
  a29=(-a29);
  res[4][1]=a29;
  res[4][2]=a03;
  a65=(-a65);
  res[4][3]=a65;
  a87=(-a87);
  res[4][4]=a87;
  res[4][5]=a19;
  a75=(-a75);
  res[4][6]=a75;
  a18=(-a18);
  res[4][7]=a18;
  res[4][8]=a28;
  a28=arg[3][0];
  a33=(a33*a28);
  a28=(a22*a33);
  res[4][9]=a28;
  a28=(a43*a33);
  res[4][10]=a28;
  a33=(a76*a33);
  res[4][11]=a33;
  a33=arg[3][1];
  a61=(a61*a33);
  a33=(a54*a61);
  res[4][12]=a33;
  a33=(a77*a61);
  res[4][13]=a33;
  a61=(a76*a61);
  res[4][14]=a61;
  a61=arg[3][2];
  a59=(a59*a61);
  a61=(a70*a59);
  res[4][15]=a61;
  a61=(a78*a59);
  res[4][16]=a61;
  a59=(a76*a59);
  res[4][17]=a59;
  res[4][18]=a38;
  a59=PMPM_R(0.);
  res[4][19]=a59;
  res[4][20]=a59;
  res[4][21]=a59;
  res[4][22]=a38;
  res[4][23]=a59;
  res[4][24]=a59;
  res[4][25]=a59;
  res[4][26]=a38;
  res[5][0]=a22;
  res[5][1]=a43;
  res[5][2]=a76;
  res[5][3]=a54;
  res[5][4]=a77;
  res[5][5]=a76;
  res[5][6]=a70;
  res[5][7]=a78;
  res[5][8]=a76;
  res[6][0]=a09;
  res[6][1]=a48;
  res[6][2]=a20;
  res[6][3]=a08;
  res[6][4]=a47;
  res[6][5]=a68;
  res[6][6]=a01;
  res[6][7]=a57;
  res[6][8]=a73;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_actuator(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_actuator_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_actuator_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_actuator_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_actuator_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_actuator_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_actuator_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_actuator_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_actuator_name_in(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "theta_dot";
    case 2: return "p";
    case 3: return "q_m";
    case 4: return "beta_tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_actuator_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x3";
    case 1: return "f_tau";
    case 2: return "g_tau";
    case 3: return "f_tau0";
    case 4: return "phi3T";
    case 5: return "T";
    case 6: return "Jp_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_actuator_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_actuator_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s0;
    case 4: return casadi_s3;
    case 5: return casadi_s1;
    case 6: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_actuator_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_actuator_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_pressure_inverse:(theta[3],x3[3])->(p[3]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=-PMPM_R(3.3333333333333331e-01);
  a01=PMPM_R(8.6602540378443837e-02);
  a02=-PMPM_R(5.0000000000000044e-02);
  a03=arg[0][1];
  casadi_real pmpm_sc12; PMPM_SINCOS(a03, pmpm_sc12, a04);
  a05=arg[0][0];
  casadi_real pmpm_sc13; PMPM_SINCOS(a05, a06, pmpm_sc13);
  a07=(a04*a06);
  a08=(a02*a07);
  a03=pmpm_sc12;
  a09=(a01*a03);
  a08=(a08-a09);
  a09=(a01*a08);
  a10=PMPM_R(3.3000000000000002e-01);
  a06=(a06*a03);
  a11=arg[0][2];
  casadi_real pmpm_sc14; PMPM_SINCOS(a11, pmpm_sc14, a12);
  a13=(a06*a12);
  a05=pmpm_sc13;
  a11=pmpm_sc14;
  a14=(a05*a11);
  a13=(a13-a14);
  a14=(a02*a13);
  a15=(a04*a12);
  a16=(a01*a15);
  a14=(a14+a16);
  a16=(a10*a14);
  a09=(a09+a16);
  a16=PMPM_R(1.0000000000000009e-01);
  a05=(a12*a05);
  a06=(a06*a11);
  a05=(a05+a06);
  a06=(a02*a05);
  a04=(a04*a11);
  a01=(a01*a04);
  a06=(a06+a01);
  a16=(a16*a06);
  a01=PMPM_R(1.2890000000000001e-01);
  a16=(a16+a01);
  a17=PMPM_R(6.6000000000000003e-01);
  a18=(a17*a08);
  a16=(a16+a18);
  a18=-PMPM_R(1.7320508075688767e-01);
  a18=(a18*a14);
  a16=(a16+a18);
  a16=pmpm_sqrt(a16);
  a09=(a09/a16);
  a18=(a09*a12);
  a19=PMPM_R(5.0000000000000044e-02);
  a19=(a19*a08);
  a08=-PMPM_R(3.3000000000000002e-01);
  a20=(a08*a06);
  a19=(a19+a20);
  a19=(a19/a16);
  a20=(a19*a11);
  a18=(a18-a20);
  a20=(a00*a18);
  a21=PMPM_R(3.3333333333333331e-01);
  a22=-PMPM_R(5.0000000000000017e-02);
  a23=(a22*a13);
  a24=-PMPM_R(8.6602540378443865e-02);
  a25=(a24*a15);
  a23=(a23+a25);
  a25=(a10*a23);
  a26=(a22*a07);
  a27=(a24*a03);
  a26=(a26-a27);
  a27=(a24*a26);
  a25=(a25+a27);
  a27=PMPM_R(1.0000000000000003e-01);
  a28=(a22*a05);
  a24=(a24*a04);
  a28=(a28+a24);
  a27=(a27*a28);
  a27=(a27+a01);
  a24=PMPM_R(1.7320508075688773e-01);
  a24=(a24*a23);
  a27=(a27+a24);
  a24=(a17*a26);
  a27=(a27+a24);
  a27=pmpm_sqrt(a27);
  a25=(a25/a27);
  a24=(a25*a12);
  a29=PMPM_R(5.0000000000000017e-02);
  a29=(a29*a26);
  a26=(a08*a28);
  a29=(a29+a26);
  a29=(a29/a27);
  a26=(a29*a11);
  a24=(a24-a26);
  a26=(a21*a24);
  a30=(a20+a26);
  a31=-PMPM_R(1.0000000000000001e-01);
  a32=PMPM_R(1.0000000000000001e-01);
  a07=(a32*a07);
  a33=PMPM_R(6.1232339957367663e-18);
  a34=(a33*a03);
  a07=(a07-a34);
  a31=(a31*a07);
  a05=(a32*a05);
  a34=(a33*a04);
  a05=(a05+a34);
  a08=(a08*a05);
  a31=(a31+a08);
  a17=(a17*a07);
  a17=(a17+a01);
  a01=-PMPM_R(2.0000000000000001e-01);
  a01=(a01*a05);
  a17=(a17+a01);
  a01=-PMPM_R(1.2246467991473533e-17);
  a13=(a32*a13);
  a08=(a33*a15);
  a13=(a13+a08);
  a01=(a01*a13);
  a17=(a17+a01);
  a17=pmpm_sqrt(a17);
  a31=(a31/a17);
  a01=(a31*a15);
  a33=(a33*a07);
  a10=(a10*a13);
  a33=(a33+a10);
  a33=(a33/a17);
  a10=(a33*a04);
  a01=(a01+a10);
  a32=(a32*a13);
  a13=-PMPM_R(6.1232339957367663e-18);
  a13=(a13*a05);
  a32=(a32+a13);
  a32=(a32/a17);
  a32=(a32*a03);
  a01=(a01-a32);
  a32=(a30*a01);
  a33=(a33*a12);
  a31=(a31*a11);
  a33=(a33-a31);
  a31=(a21*a33);
  a20=(a20+a31);
  a29=(a29*a15);
  a25=(a25*a04);
  a29=(a29+a25);
  a25=PMPM_R(8.6602540378443865e-02);
  a25=(a25*a28);
  a22=(a22*a23);
  a25=(a25+a22);
  a25=(a25/a27);
  a25=(a25*a03);
  a29=(a29-a25);
  a25=(a20*a29);
  a32=(a32-a25);
  a31=(a31-a26);
  a19=(a19*a15);
  a09=(a09*a04);
  a19=(a19+a09);
  a09=-PMPM_R(8.6602540378443837e-02);
  a09=(a09*a06);
  a02=(a02*a14);
  a09=(a09+a02);
  a09=(a09/a16);
  a09=(a09*a03);
  a19=(a19-a09);
  a09=(a31*a19);
  a32=(a32+a09);
  a30=(a30/a32);
  a09=arg[1][0];
  a30=(a30*a09);
  a03=PMPM_R(8473.);
  a02=PMPM_R(3.3333333333333335e+00);
  a14=PMPM_R(3.5999999999999999e-01);
  a17=(a14-a17);
  a06=(a02*a17);
  a04=casadi_sq(a06);
  a04=(a03*a04);
  a15=-PMPM_R(2.9500000000000000e+01);
  a04=(a04+a15);
  a26=-PMPM_R(10440.);
  a17=(a26*a17);
  a04=(a04+a17);
  a30=(a30-a04);
  a00=(a00*a19);
  a04=(a21*a29);
  a17=(a00+a04);
  a17=(a17/a32);
  a25=arg[1][1];
  a17=(a17*a25);
  a30=(a30-a17);
  a17=(a29*a18);
  a22=(a24*a19);
  a17=(a17-a22);
  a17=(a17/a32);
  a22=arg[1][2];
  a17=(a17*a22);
  a30=(a30+a17);
  a17=PMPM_R(4.2700000000000004e-03);
  a23=PMPM_R(1.);
  a06=(a23-a06);
  a06=casadi_sq(a06);
  a06=(a17*a06);
  a28=-PMPM_R(1.6999999999999999e-03);
  a06=(a06+a28);
  a30=(a30/a06);
  res[0][0]=a30;
  a21=(a21*a01);
  a00=(a00+a21);
  a00=(a00/a32);
  a00=(a00*a25);
  a20=(a20/a32);
  a20=(a20*a09);
  a27=(a14-a27);
  a30=(a02*a27);
  a06=casadi_sq(a30);
  a06=(a03*a06);
  a06=(a06+a15);
  a27=(a26*a27);
  a06=(a06+a27);
  a20=(a20+a06);
  a00=(a00-a20);
  a19=(a33*a19);
  a18=(a01*a18);
  a19=(a19-a18);
  a19=(a19/a32);
  a19=(a19*a22);
  a00=(a00+a19);
  a30=(a23-a30);
  a30=casadi_sq(a30);
  a30=(a17*a30);
  a30=(a30+a28);
  a00=(a00/a30);
  res[0][1]=a00;
  a31=(a31/a32);
  a31=(a31*a09);
  a14=(a14-a16);
  a02=(a02*a14);
  a16=casadi_sq(a02);
  a03=(a03*a16);
  a03=(a03+a15);
  a26=(a26*a14);
  a03=(a03+a26);
  a31=(a31-a03);
  a04=(a04-a21);
  a04=(a04/a32);
  a04=(a04*a25);
  a31=(a31+a04);
  a01=(a01*a24);
  a33=(a33*a29);
  a01=(a01-a33);
  a01=(a01/a32);
  a01=(a01*a22);
  a31=(a31+a01);
  a23=(a23-a02);
  a23=casadi_sq(a23);
  a17=(a17*a23);
  a17=(a17+a28);
  a31=(a31/a17);
  res[0][2]=a31;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_pressure_inverse(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_pressure_inverse_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_pressure_inverse_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_pressure_inverse_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_pressure_inverse_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_pressure_inverse_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_pressure_inverse_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_pressure_inverse_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_pressure_inverse_name_in(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "x3";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_pressure_inverse_name_out(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_pressure_inverse_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_pressure_inverse_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_pressure_inverse_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_pressure_inverse_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_tau_d:(theta[3],theta_dot[3],beta_p[5],yd[2],yd_dot[2],yd_ddot[2],yd_dddot[2],design[35])->(tau_d[3],dtau_dx1[3x3],dtau_dx2[3x3],dtau_dbeta[3x5],dtau_dt[3],z2[2],sigma2[5],phi2T[2x5]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132;
  a000=arg[2][3];
  a001=PMPM_R(1.0000000000000001e-01);
  a002=PMPM_R(3.3000000000000002e-01);
  a003=arg[0][2];
  casadi_real pmpm_sc15; PMPM_SINCOS(a003, pmpm_sc15, a004);
  a005=arg[0][1];
  casadi_real pmpm_sc16; PMPM_SINCOS(a005, a006, pmpm_sc16);
  a007=(a004*a006);
  a008=arg[0][0];
  casadi_real pmpm_sc17; PMPM_SINCOS(a008, a009, pmpm_sc17);
  a010=(a007*a009);
  a011=pmpm_sc17;
  a003=pmpm_sc15;
  a012=(a011*a003);
  a010=(a010-a012);
  a012=(a001*a010);
  a013=PMPM_R(6.1232339957367663e-18);
  a014=pmpm_sc16;
  a015=(a014*a004);
  a016=(a013*a015);
  a012=(a012+a016);
  a016=(a002*a012);
  a017=(a014*a009);
  a018=(a001*a017);
  a019=(a013*a006);
  a018=(a018-a019);
  a019=(a013*a018);
  a019=(a016+a019);
  a020=PMPM_R(6.6000000000000003e-01);
  a021=(a020*a018);
  a022=PMPM_R(1.2890000000000001e-01);
  a021=(a021+a022);
  a023=-PMPM_R(2.0000000000000001e-01);
  a024=(a004*a011);
  a025=(a003*a006);
  a026=(a025*a009);
  a024=(a024+a026);
  a026=(a001*a024);
  a027=(a014*a003);
  a028=(a013*a027);
  a026=(a026+a028);
  a023=(a023*a026);
  a021=(a021+a023);
  a023=-PMPM_R(1.2246467991473533e-17);
  a023=(a023*a012);
  a021=(a021+a023);
  a023=pmpm_sqrt(a021);
  a028=(a019/a023);
  a029=(a028*a004);
  a030=-PMPM_R(1.0000000000000001e-01);
  a031=(a030*a018);
  a032=-PMPM_R(3.3000000000000002e-01);
  a033=(a032*a026);
  a031=(a031+a033);
  a033=(a031/a023);
  a034=(a033*a003);
  a029=(a029-a034);
  a034=casadi_sq(a029);
  a034=(a001*a034);
  a035=PMPM_R(2.9999999999999999e-02);
  a036=casadi_sq(a011);
  a036=(a035*a036);
  a034=(a034+a036);
  a036=-PMPM_R(5.0000000000000017e-02);
  a037=(a036*a010);
  a038=-PMPM_R(8.6602540378443865e-02);
  a039=(a038*a015);
  a037=(a037+a039);
  a039=(a002*a037);
  a040=(a036*a017);
  a041=(a038*a006);
  a040=(a040-a041);
  a041=(a038*a040);
  a041=(a039+a041);
  a042=PMPM_R(1.0000000000000003e-01);
  a036=(a036*a024);
  a043=(a038*a027);
  a036=(a036+a043);
  a042=(a042*a036);
  a042=(a042+a022);
  a043=PMPM_R(1.7320508075688773e-01);
  a043=(a043*a037);
  a042=(a042+a043);
  a043=(a020*a040);
  a042=(a042+a043);
  a043=pmpm_sqrt(a042);
  a044=(a041/a043);
  a045=(a044*a004);
  a046=PMPM_R(5.0000000000000017e-02);
  a047=(a046*a040);
  a048=(a032*a036);
  a047=(a047+a048);
  a048=(a047/a043);
  a049=(a048*a003);
  a045=(a045-a049);
  a049=casadi_sq(a045);
  a049=(a001*a049);
  a034=(a034+a049);
  a049=-PMPM_R(5.0000000000000044e-02);
  a010=(a049*a010);
  a050=PMPM_R(8.6602540378443837e-02);
  a051=(a050*a015);
  a010=(a010+a051);
  a051=(a002*a010);
  a017=(a049*a017);
  a052=(a050*a006);
  a017=(a017-a052);
  a052=(a050*a017);
  a052=(a051+a052);
  a053=PMPM_R(1.0000000000000009e-01);
  a049=(a049*a024);
  a024=(a050*a027);
  a049=(a049+a024);
  a053=(a053*a049);
  a053=(a053+a022);
  a020=(a020*a017);
  a053=(a053+a020);
  a020=-PMPM_R(1.7320508075688767e-01);
  a020=(a020*a010);
  a053=(a053+a020);
  a020=pmpm_sqrt(a053);
  a022=(a052/a020);
  a024=(a022*a004);
  a054=PMPM_R(5.0000000000000044e-02);
  a055=(a054*a017);
  a032=(a032*a049);
  a055=(a055+a032);
  a032=(a055/a020);
  a056=(a032*a003);
  a024=(a024-a056);
  a056=casadi_sq(a024);
  a056=(a001*a056);
  a034=(a034+a056);
  a056=PMPM_R(2.0000000000000000e-02);
  a057=casadi_sq(a009);
  a056=(a056*a057);
  a034=(a034+a056);
  a056=(a033*a015);
  a057=(a028*a027);
  a056=(a056+a057);
  a057=(a001*a012);
  a058=-PMPM_R(6.1232339957367663e-18);
  a058=(a058*a026);
  a058=(a057+a058);
  a059=(a058/a023);
  a060=(a059*a006);
  a056=(a056-a060);
  a060=casadi_sq(a056);
  a060=(a001*a060);
  a060=(a060+a035);
  a035=(a048*a015);
  a061=(a044*a027);
  a035=(a035+a061);
  a061=PMPM_R(8.6602540378443865e-02);
  a062=(a061*a036);
  a063=(a046*a037);
  a062=(a062-a063);
  a064=(a062/a043);
  a065=(a064*a006);
  a035=(a035-a065);
  a065=casadi_sq(a035);
  a065=(a001*a065);
  a060=(a060+a065);
  a065=(a032*a015);
  a066=(a022*a027);
  a065=(a065+a066);
  a066=-PMPM_R(8.6602540378443837e-02);
  a066=(a066*a049);
  a067=(a054*a010);
  a066=(a066-a067);
  a068=(a066/a020);
  a069=(a068*a006);
  a065=(a065-a069);
  a069=casadi_sq(a065);
  a069=(a001*a069);
  a060=(a060+a069);
  a069=(a060*a034);
  a070=(a001*a056);
  a071=(a029*a070);
  a072=(a001*a035);
  a073=(a045*a072);
  a071=(a071+a073);
  a073=(a001*a065);
  a074=(a024*a073);
  a071=(a071+a074);
  a074=casadi_sq(a071);
  a069=(a069-a074);
  a074=(a034/a069);
  a075=arg[1][0];
  a076=arg[4][0];
  a077=(a075-a076);
  a078=arg[3][0];
  a008=(a008-a078);
  a078=arg[7][0];
  a008=(a008*a078);
  a008=(a077+a008);
  a079=(a074*a008);
  a080=(a071/a069);
  a081=arg[1][1];
  a082=arg[4][1];
  a083=(a081-a082);
  a084=arg[3][1];
  a005=(a005-a084);
  a084=arg[7][1];
  a005=(a005*a084);
  a005=(a083+a005);
  a085=(a080*a005);
  a079=(a079-a085);
  a085=arg[7][21];
  a086=(a079/a085);
  a087=PMPM_R(2.5000000000000000e-01);
  a088=PMPM_R(9.4999999999999996e-01);
  a089=(a015*a075);
  a090=(a003*a081);
  a091=(a089-a090);
  a092=(a091*a015);
  a093=casadi_sq(a092);
  a094=PMPM_R(9.9999999999999995e-07);
  a093=(a093+a094);
  a093=pmpm_sqrt(a093);
  a095=(a088*a093);
  a096=PMPM_R(1.2012005999998500e+01);
  a097=arg[7][26];
  a096=(a096+a097);
  a095=(a095+a096);
  a096=(a027*a075);
  a097=(a004*a081);
  a098=(a096+a097);
  a099=(a098*a027);
  a100=casadi_sq(a099);
  a100=(a100+a094);
  a100=pmpm_sqrt(a100);
  a101=(a088*a100);
  a095=(a095+a101);
  a101=arg[1][2];
  a102=(a006*a075);
  a103=(a101-a102);
  a103=(a103*a006);
  a104=casadi_sq(a103);
  a104=(a104+a094);
  a104=pmpm_sqrt(a104);
  a105=(a088*a104);
  a095=(a095+a105);
  a105=casadi_sq(a095);
  a105=(a087*a105);
  a106=(a086*a105);
  a000=(a000-a106);
  a106=arg[5][0];
  a077=(a077*a078);
  a077=(a106-a077);
  a107=arg[7][2];
  a108=(a008*a107);
  a077=(a077-a108);
  a108=(a060*a077);
  a000=(a000+a108);
  a108=arg[5][1];
  a083=(a083*a084);
  a083=(a108-a083);
  a109=arg[7][3];
  a110=(a005*a109);
  a083=(a083-a110);
  a110=(a071*a083);
  a000=(a000+a110);
  a110=arg[2][0];
  a111=(a092*a110);
  a000=(a000+a111);
  a111=arg[2][1];
  a112=(a099*a111);
  a000=(a000+a112);
  a112=arg[2][2];
  a113=(a103*a112);
  a000=(a000-a113);
  res[0][0]=a000;
  a000=arg[2][4];
  a069=(a060/a069);
  a113=(a069*a005);
  a114=(a080*a008);
  a113=(a113-a114);
  a114=arg[7][22];
  a115=(a113/a114);
  a091=(a091*a003);
  a116=casadi_sq(a091);
  a116=(a116+a094);
  a116=pmpm_sqrt(a116);
  a117=(a088*a116);
  a118=PMPM_R(1.2012955999998500e+01);
  a119=arg[7][27];
  a118=(a118+a119);
  a117=(a117+a118);
  a098=(a098*a004);
  a118=casadi_sq(a098);
  a118=(a118+a094);
  a118=pmpm_sqrt(a118);
  a094=(a088*a118);
  a117=(a117+a094);
  a094=casadi_sq(a117);
  a087=(a087*a094);
  a094=(a115*a087);
  a000=(a000-a094);
  a094=(a071*a077);
  a000=(a000+a094);
  a094=(a034*a083);
  a000=(a000+a094);
  a094=(a091*a110);
  a000=(a000-a094);
  a094=(a098*a111);
  a000=(a000+a094);
  res[0][1]=a000;
  a000=PMPM_R(150.);
  res[0][2]=a000;
  a000=(a026*a015);
  a094=(a012*a027);
  a000=(a000-a094);
  a094=(a000/a023);
  a030=(a030*a094);
  a119=(a001/a023);
  a120=(a012*a006);
  a121=(a018*a015);
  a120=(a120+a121);
  a121=(a119*a120);
  a122=(a013/a023);
  a123=(a018*a027);
  a124=(a026*a006);
  a123=(a123+a124);
  a124=(a122*a123);
  a121=(a121-a124);
  a124=(a002/a023);
  a000=(a124*a000);
  a121=(a121+a000);
  a121=(a121/a021);
  a000=(a121*a031);
  a030=(a030-a000);
  a000=(a124*a120);
  a030=(a030+a000);
  a000=(a030*a015);
  a013=(a013*a094);
  a094=(a121*a019);
  a013=(a013-a094);
  a094=(a124*a123);
  a013=(a013+a094);
  a094=(a013*a027);
  a000=(a000+a094);
  a123=(a119*a123);
  a121=(a121*a058);
  a123=(a123-a121);
  a120=(a122*a120);
  a123=(a123+a120);
  a123=(a123*a006);
  a000=(a000-a123);
  a123=PMPM_R(2.0000000000000001e-01);
  a056=(a123*a056);
  a120=(a000*a056);
  a121=(a036*a015);
  a094=(a037*a027);
  a121=(a121-a094);
  a094=(a121/a043);
  a125=(a046*a094);
  a061=(a061/a043);
  a126=(a040*a027);
  a127=(a036*a006);
  a126=(a126+a127);
  a127=(a061*a126);
  a046=(a046/a043);
  a128=(a037*a006);
  a129=(a040*a015);
  a128=(a128+a129);
  a129=(a046*a128);
  a127=(a127-a129);
  a129=(a002/a043);
  a121=(a129*a121);
  a127=(a127+a121);
  a127=(a127/a042);
  a121=(a127*a047);
  a125=(a125-a121);
  a121=(a129*a128);
  a125=(a125+a121);
  a121=(a125*a015);
  a038=(a038*a094);
  a094=(a127*a041);
  a038=(a038-a094);
  a094=(a129*a126);
  a038=(a038+a094);
  a094=(a038*a027);
  a121=(a121+a094);
  a127=(a127*a062);
  a128=(a061*a128);
  a127=(a127+a128);
  a126=(a046*a126);
  a127=(a127+a126);
  a127=(a127*a006);
  a121=(a121+a127);
  a035=(a123*a035);
  a127=(a121*a035);
  a120=(a120+a127);
  a127=(a049*a015);
  a126=(a010*a027);
  a127=(a127-a126);
  a126=(a127/a020);
  a128=(a054*a126);
  a002=(a002/a020);
  a127=(a002*a127);
  a054=(a054/a020);
  a094=(a010*a006);
  a130=(a017*a015);
  a094=(a094+a130);
  a130=(a054*a094);
  a127=(a127-a130);
  a130=(a050/a020);
  a131=(a017*a027);
  a132=(a049*a006);
  a131=(a131+a132);
  a132=(a130*a131);
  a127=(a127-a132);
  a127=(a127/a053);
  a132=(a127*a055);
  a128=(a128-a132);
  a132=(a002*a094);
  a128=(a128+a132);
  a132=(a128*a015);
  a050=(a050*a126);
  a126=(a127*a052);
  a050=(a050-a126);
  a126=(a002*a131);
  a050=(a050+a126);
  a126=(a050*a027);
  a132=(a132+a126);
  a094=(a130*a094);
  a127=(a127*a066);
  a094=(a094-a127);
  a131=(a054*a131);
  a094=(a094-a131);
  a094=(a094*a006);
  a132=(a132-a094);
  a065=(a123*a065);
  a094=(a132*a065);
  a120=(a120+a094);
  a094=(a120*a077);
  a120=(a079*a120);
  a120=(a078-a120);
  a013=(a013*a004);
  a030=(a030*a003);
  a013=(a013-a030);
  a030=(a013*a070);
  a038=(a038*a004);
  a125=(a125*a003);
  a038=(a038-a125);
  a125=(a038*a072);
  a030=(a030+a125);
  a050=(a050*a004);
  a128=(a128*a003);
  a050=(a050-a128);
  a128=(a050*a073);
  a030=(a030+a128);
  a128=(a001*a029);
  a000=(a000*a128);
  a030=(a030+a000);
  a000=(a001*a045);
  a121=(a121*a000);
  a030=(a030+a121);
  a001=(a001*a024);
  a132=(a132*a001);
  a030=(a030+a132);
  a132=(a113*a030);
  a120=(a120-a132);
  a132=(a120*a074);
  a121=(a079*a030);
  a029=(a123*a029);
  a013=(a013*a029);
  a045=(a123*a045);
  a038=(a038*a045);
  a013=(a013+a038);
  a123=(a123*a024);
  a050=(a050*a123);
  a013=(a013+a050);
  a050=PMPM_R(5.9999999999999998e-02);
  a050=(a050*a011);
  a050=(a050*a009);
  a013=(a013-a050);
  a050=PMPM_R(4.0000000000000001e-02);
  a050=(a050*a009);
  a050=(a050*a011);
  a013=(a013+a050);
  a050=(a113*a013);
  a121=(a121+a050);
  a050=(a121*a080);
  a132=(a132+a050);
  a105=(a105/a085);
  a132=(a132*a105);
  a085=(a078*a107);
  a050=(a060*a085);
  a132=(a132+a050);
  a094=(a094-a132);
  a132=(a030*a083);
  a094=(a094+a132);
  res[1][0]=a094;
  a120=(a120*a080);
  a121=(a121*a069);
  a120=(a120+a121);
  a087=(a087/a114);
  a120=(a120*a087);
  a085=(a071*a085);
  a120=(a120-a085);
  a030=(a030*a077);
  a120=(a120+a030);
  a013=(a013*a083);
  a120=(a120+a013);
  res[1][1]=a120;
  a120=PMPM_R(0.);
  res[1][2]=a120;
  a013=(a018*a003);
  a030=(a119*a013);
  a018=(a018*a004);
  a085=(a122*a018);
  a030=(a030+a085);
  a085=(a026*a003);
  a114=(a012*a004);
  a085=(a085+a114);
  a114=(a124*a085);
  a030=(a030+a114);
  a030=(a030/a021);
  a114=(a030*a031);
  a121=(a124*a013);
  a114=(a114-a121);
  a121=(a119*a085);
  a114=(a114+a121);
  a121=(a114*a015);
  a094=(a030*a019);
  a132=(a124*a018);
  a094=(a094+a132);
  a085=(a122*a085);
  a094=(a094-a085);
  a085=(a094*a027);
  a121=(a121+a085);
  a030=(a030*a058);
  a018=(a119*a018);
  a030=(a030+a018);
  a013=(a122*a013);
  a030=(a030-a013);
  a030=(a030*a006);
  a121=(a121-a030);
  a030=(a033*a007);
  a121=(a121-a030);
  a030=(a028*a025);
  a121=(a121-a030);
  a059=(a059*a014);
  a121=(a121-a059);
  a059=(a121*a056);
  a030=(a040*a004);
  a013=(a129*a030);
  a040=(a040*a003);
  a018=(a046*a040);
  a085=(a061*a030);
  a018=(a018+a085);
  a085=(a036*a003);
  a132=(a037*a004);
  a085=(a085+a132);
  a132=(a129*a085);
  a018=(a018-a132);
  a018=(a018/a042);
  a132=(a018*a041);
  a013=(a013-a132);
  a132=(a061*a085);
  a013=(a013+a132);
  a132=(a013*a027);
  a050=(a018*a047);
  a085=(a046*a085);
  a050=(a050+a085);
  a085=(a129*a040);
  a050=(a050+a085);
  a085=(a050*a015);
  a132=(a132-a085);
  a040=(a061*a040);
  a018=(a018*a062);
  a040=(a040-a018);
  a030=(a046*a030);
  a040=(a040-a030);
  a040=(a040*a006);
  a132=(a132-a040);
  a040=(a048*a007);
  a132=(a132-a040);
  a040=(a044*a025);
  a132=(a132-a040);
  a064=(a064*a014);
  a132=(a132-a064);
  a064=(a132*a035);
  a059=(a059+a064);
  a064=(a017*a004);
  a040=(a002*a064);
  a017=(a017*a003);
  a030=(a054*a017);
  a018=(a049*a003);
  a085=(a010*a004);
  a018=(a018+a085);
  a085=(a002*a018);
  a030=(a030-a085);
  a085=(a130*a064);
  a030=(a030-a085);
  a030=(a030/a053);
  a085=(a030*a052);
  a040=(a040-a085);
  a085=(a130*a018);
  a040=(a040-a085);
  a085=(a040*a027);
  a011=(a030*a055);
  a018=(a054*a018);
  a011=(a011+a018);
  a018=(a002*a017);
  a011=(a011+a018);
  a018=(a011*a015);
  a085=(a085-a018);
  a030=(a030*a066);
  a017=(a130*a017);
  a030=(a030+a017);
  a064=(a054*a064);
  a030=(a030+a064);
  a030=(a030*a006);
  a085=(a085+a030);
  a030=(a032*a007);
  a085=(a085-a030);
  a030=(a022*a025);
  a085=(a085-a030);
  a068=(a068*a014);
  a085=(a085-a068);
  a068=(a085*a065);
  a059=(a059+a068);
  a068=(a079*a059);
  a094=(a094*a004);
  a114=(a114*a003);
  a094=(a094-a114);
  a114=(a094*a070);
  a050=(a050*a003);
  a013=(a013*a004);
  a050=(a050+a013);
  a013=(a050*a072);
  a114=(a114+a013);
  a011=(a011*a003);
  a040=(a040*a004);
  a011=(a011+a040);
  a040=(a011*a073);
  a114=(a114+a040);
  a121=(a121*a128);
  a114=(a114+a121);
  a132=(a132*a000);
  a114=(a114+a132);
  a085=(a085*a001);
  a114=(a114+a085);
  a085=(a113*a114);
  a068=(a068+a085);
  a085=(a068*a074);
  a132=(a079*a114);
  a132=(a084-a132);
  a094=(a094*a029);
  a050=(a050*a045);
  a094=(a094+a050);
  a011=(a011*a123);
  a094=(a094+a011);
  a011=(a113*a094);
  a132=(a132-a011);
  a011=(a132*a080);
  a085=(a085+a011);
  a085=(a085*a105);
  a011=PMPM_R(5.0000000000000000e-01);
  a086=(a011*a086);
  a086=(a086*a095);
  a095=(a088*a092);
  a095=(a095/a093);
  a093=-PMPM_R(2.);
  a050=(a093*a089);
  a050=(a090+a050);
  a121=(a050*a007);
  a040=(a095*a121);
  a013=(a088*a099);
  a013=(a013/a100);
  a100=(a093*a096);
  a100=(a100-a097);
  a030=(a100*a025);
  a064=(a013*a030);
  a040=(a040+a064);
  a064=(a088*a103);
  a064=(a064/a104);
  a102=(a093*a102);
  a102=(a102+a101);
  a102=(a102*a014);
  a014=(a064*a102);
  a040=(a040+a014);
  a040=(a086*a040);
  a085=(a085-a040);
  a040=(a084*a109);
  a014=(a071*a040);
  a085=(a085-a014);
  a059=(a059*a077);
  a085=(a085+a059);
  a059=(a114*a083);
  a085=(a085+a059);
  a121=(a121*a110);
  a085=(a085+a121);
  a030=(a030*a111);
  a085=(a085+a030);
  a102=(a102*a112);
  a085=(a085-a102);
  res[1][3]=a085;
  a011=(a011*a115);
  a011=(a011*a117);
  a117=(a088*a091);
  a117=(a117/a116);
  a116=(a003*a075);
  a007=(a116*a007);
  a115=(a117*a007);
  a088=(a088*a098);
  a088=(a088/a118);
  a075=(a004*a075);
  a025=(a075*a025);
  a118=(a088*a025);
  a115=(a115+a118);
  a115=(a011*a115);
  a068=(a068*a080);
  a132=(a132*a069);
  a068=(a068+a132);
  a068=(a068*a087);
  a115=(a115-a068);
  a040=(a034*a040);
  a115=(a115-a040);
  a114=(a114*a077);
  a115=(a115+a114);
  a094=(a094*a083);
  a115=(a115+a094);
  a007=(a007*a110);
  a115=(a115+a007);
  a025=(a025*a111);
  a115=(a115-a025);
  res[1][4]=a115;
  res[1][5]=a120;
  a115=(a015*a004);
  a115=(a115*a081);
  a050=(a050*a027);
  a115=(a115-a050);
  a050=(a095*a115);
  a100=(a100*a015);
  a025=(a027*a003);
  a025=(a025*a081);
  a100=(a100+a025);
  a025=(a013*a100);
  a050=(a050+a025);
  a050=(a086*a050);
  a025=(a122*a026);
  a057=(a057/a023);
  a025=(a025-a057);
  a025=(a025/a021);
  a031=(a025*a031);
  a016=(a016/a023);
  a031=(a031+a016);
  a016=(a031*a003);
  a019=(a025*a019);
  a124=(a124*a026);
  a019=(a019+a124);
  a124=(a019*a004);
  a016=(a016-a124);
  a124=(a033*a004);
  a016=(a016-a124);
  a124=(a028*a003);
  a016=(a016-a124);
  a070=(a070*a016);
  a063=(a063/a043);
  a124=(a061*a036);
  a063=(a063-a124);
  a063=(a063/a042);
  a047=(a063*a047);
  a039=(a039/a043);
  a047=(a047+a039);
  a039=(a047*a003);
  a041=(a063*a041);
  a129=(a129*a036);
  a041=(a041+a129);
  a129=(a041*a004);
  a039=(a039-a129);
  a129=(a048*a004);
  a039=(a039-a129);
  a129=(a044*a003);
  a039=(a039-a129);
  a072=(a072*a039);
  a070=(a070+a072);
  a067=(a067/a020);
  a072=(a130*a049);
  a067=(a067+a072);
  a067=(a067/a053);
  a055=(a067*a055);
  a051=(a051/a020);
  a055=(a055+a051);
  a051=(a055*a003);
  a052=(a067*a052);
  a002=(a002*a049);
  a052=(a052+a002);
  a002=(a052*a004);
  a051=(a051-a002);
  a002=(a032*a004);
  a051=(a051-a002);
  a002=(a022*a003);
  a051=(a051-a002);
  a073=(a073*a051);
  a070=(a070+a073);
  a025=(a025*a058);
  a119=(a119*a026);
  a025=(a025+a119);
  a122=(a122*a012);
  a025=(a025+a122);
  a025=(a025*a006);
  a031=(a031*a015);
  a019=(a019*a027);
  a031=(a031+a019);
  a025=(a025-a031);
  a033=(a033*a027);
  a025=(a025-a033);
  a028=(a028*a015);
  a025=(a025+a028);
  a128=(a128*a025);
  a070=(a070+a128);
  a044=(a044*a015);
  a047=(a047*a015);
  a041=(a041*a027);
  a047=(a047+a041);
  a061=(a061*a037);
  a063=(a063*a062);
  a061=(a061-a063);
  a046=(a046*a036);
  a061=(a061+a046);
  a061=(a061*a006);
  a047=(a047+a061);
  a048=(a048*a027);
  a047=(a047+a048);
  a044=(a044-a047);
  a000=(a000*a044);
  a070=(a070+a000);
  a022=(a022*a015);
  a055=(a055*a015);
  a052=(a052*a027);
  a055=(a055+a052);
  a054=(a054*a049);
  a067=(a067*a066);
  a130=(a130*a010);
  a067=(a067+a130);
  a054=(a054-a067);
  a054=(a054*a006);
  a055=(a055+a054);
  a032=(a032*a027);
  a055=(a055+a032);
  a022=(a022-a055);
  a001=(a001*a022);
  a070=(a070+a001);
  a001=(a079*a070);
  a029=(a029*a016);
  a045=(a045*a039);
  a029=(a029+a045);
  a123=(a123*a051);
  a029=(a029+a123);
  a123=(a113*a029);
  a001=(a001+a123);
  a123=(a001*a080);
  a056=(a056*a025);
  a035=(a035*a044);
  a056=(a056+a035);
  a065=(a065*a022);
  a056=(a056+a065);
  a065=(a079*a056);
  a022=(a113*a070);
  a065=(a065+a022);
  a022=(a065*a074);
  a123=(a123-a022);
  a123=(a123*a105);
  a050=(a050-a123);
  a056=(a056*a077);
  a050=(a050+a056);
  a056=(a070*a083);
  a050=(a050+a056);
  a115=(a115*a110);
  a050=(a050-a115);
  a100=(a100*a111);
  a050=(a050-a100);
  res[1][6]=a050;
  a070=(a070*a077);
  a065=(a065*a080);
  a001=(a001*a069);
  a065=(a065-a001);
  a065=(a065*a087);
  a090=(a093*a090);
  a089=(a089+a090);
  a089=(a089*a004);
  a116=(a116*a027);
  a089=(a089-a116);
  a116=(a117*a089);
  a093=(a093*a097);
  a093=(a093-a096);
  a093=(a093*a003);
  a075=(a075*a015);
  a093=(a093+a075);
  a075=(a088*a093);
  a116=(a116+a075);
  a116=(a011*a116);
  a065=(a065+a116);
  a070=(a070-a065);
  a029=(a029*a083);
  a070=(a070+a029);
  a089=(a089*a110);
  a070=(a070-a089);
  a093=(a093*a111);
  a070=(a070+a093);
  res[1][7]=a070;
  res[1][8]=a120;
  a070=casadi_sq(a015);
  a093=(a070*a110);
  a070=(a095*a070);
  a089=casadi_sq(a027);
  a029=(a013*a089);
  a070=(a070+a029);
  a029=casadi_sq(a006);
  a083=(a064*a029);
  a070=(a070-a083);
  a070=(a086*a070);
  a083=(a074*a105);
  a070=(a070+a083);
  a083=(a078+a107);
  a065=(a060*a083);
  a070=(a070+a065);
  a093=(a093-a070);
  a089=(a089*a111);
  a093=(a093+a089);
  a029=(a112*a029);
  a093=(a093+a029);
  res[2][0]=a093;
  a093=(a080*a087);
  a015=(a015*a003);
  a029=(a117*a015);
  a027=(a027*a004);
  a089=(a088*a027);
  a029=(a029+a089);
  a029=(a011*a029);
  a093=(a093-a029);
  a083=(a071*a083);
  a093=(a093-a083);
  a083=(a015*a110);
  a093=(a093-a083);
  a029=(a027*a111);
  a093=(a093+a029);
  res[2][1]=a093;
  res[2][2]=a120;
  a093=(a080*a105);
  a013=(a013*a027);
  a095=(a095*a015);
  a013=(a013-a095);
  a013=(a086*a013);
  a093=(a093-a013);
  a013=(a084+a109);
  a095=(a071*a013);
  a093=(a093-a095);
  a093=(a093-a083);
  a093=(a093+a029);
  res[2][3]=a093;
  a003=casadi_sq(a003);
  a110=(a110*a003);
  a004=casadi_sq(a004);
  a088=(a088*a004);
  a117=(a117*a003);
  a088=(a088-a117);
  a011=(a011*a088);
  a088=(a069*a087);
  a011=(a011+a088);
  a013=(a034*a013);
  a011=(a011+a013);
  a110=(a110-a011);
  a111=(a111*a004);
  a110=(a110+a111);
  res[2][4]=a110;
  res[2][5]=a120;
  a064=(a064*a006);
  a086=(a086*a064);
  a112=(a112*a006);
  a086=(a086+a112);
  a086=(-a086);
  res[2][6]=a086;
  res[2][7]=a120;
  res[2][8]=a120;
  res[3][0]=a092;
  a086=(-a091);
  res[3][1]=a086;
  res[3][2]=a120;
  res[3][3]=a099;
  res[3][4]=a098;
  res[3][5]=a120;
  a086=(-a103);
  res[3][6]=a086;
  res[3][7]=a120;
  res[3][8]=a120;
  a086=PMPM_R(1.);
  res[3][9]=a086;
  res[3][10]=a120;
  res[3][11]=a120;
  res[3][12]=a120;
  res[3][13]=a086;
  res[3][14]=a120;
  a086=(a078*a106);
  a112=arg[6][0];
  a086=(a086+a112);
  a078=(a078*a076);
  a078=(a078+a106);
  a107=(a078*a107);
  a086=(a086+a107);
  a060=(a060*a086);
  a082=(a084*a082);
  a082=(a082+a108);
  a107=(a080*a082);
  a074=(a074*a078);
  a107=(a107-a074);
  a107=(a107*a105);
  a060=(a060-a107);
  a084=(a084*a108);
  a108=arg[6][1];
  a084=(a084+a108);
  a109=(a082*a109);
  a084=(a084+a109);
  a109=(a071*a084);
  a060=(a060+a109);
  res[4][0]=a060;
  a071=(a071*a086);
  a080=(a080*a078);
  a069=(a069*a082);
  a080=(a080-a069);
  a080=(a080*a087);
  a071=(a071-a080);
  a034=(a034*a084);
  a071=(a071+a034);
  res[4][1]=a071;
  res[4][2]=a120;
  res[5][0]=a008;
  res[5][1]=a005;
  a005=(a113*a091);
  a008=(a079*a092);
  a005=(a005-a008);
  res[6][0]=a005;
  a005=(a079*a099);
  a008=(a113*a098);
  a005=(a005+a008);
  a005=(-a005);
  res[6][1]=a005;
  a005=(a079*a103);
  res[6][2]=a005;
  a079=(-a079);
  res[6][3]=a079;
  a113=(-a113);
  res[6][4]=a113;
  a092=(-a092);
  res[7][0]=a092;
  res[7][1]=a091;
  a099=(-a099);
  res[7][2]=a099;
  a098=(-a098);
  res[7][3]=a098;
  res[7][4]=a103;
  res[7][5]=a120;
  a103=-PMPM_R(1.);
  res[7][6]=a103;
  res[7][7]=a120;
  res[7][8]=a120;
  res[7][9]=a103;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_tau_d(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_tau_d_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_tau_d_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_tau_d_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_tau_d_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_tau_d_n_in(void) { return 8;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_tau_d_n_out(void) { return 8;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_tau_d_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_tau_d_name_in(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "theta_dot";
    case 2: return "beta_p";
    case 3: return "yd";
    case 4: return "yd_dot";
    case 5: return "yd_ddot";
    case 6: return "yd_dddot";
    case 7: return "design";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_tau_d_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau_d";
    case 1: return "dtau_dx1";
    case 2: return "dtau_dx2";
    case 3: return "dtau_dbeta";
    case 4: return "dtau_dt";
    case 5: return "z2";
    case 6: return "sigma2";
    case 7: return "phi2T";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_tau_d_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s4;
    case 3: return casadi_s5;
    case 4: return casadi_s5;
    case 5: return casadi_s5;
    case 6: return casadi_s5;
    case 7: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_tau_d_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s7;
    case 4: return casadi_s0;
    case 5: return casadi_s5;
    case 6: return casadi_s4;
    case 7: return casadi_s8;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_tau_d_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_tau_d_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_adapt:(beta_p[5],sigma2[5],beta_tau[9],sigma3[9],design[35])->(beta_p_rate[5],beta_p_next[5],beta_tau_rate[9],beta_tau_next[9]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27;
  a00=arg[4][7];
  a01=arg[1][0];
  a00=(a00*a01);
  a01=PMPM_R(1.);
  a02=arg[0][0];
  a03=(a01<=a02);
  a04=PMPM_R(0.);
  a05=casadi_fmax(a04,a00);
  a03=(a03?a05:0);
  a05=PMPM_R(5.0000000000000003e-02);
  a06=(a02<=a05);
  a07=casadi_fmin(a04,a00);
  a06=(a06?a07:0);
  a03=(a03+a06);
  a03=(a00-a03);
  res[0][0]=a03;
  a03=arg[4][8];
  a06=arg[1][1];
  a03=(a03*a06);
  a06=arg[0][1];
  a07=(a01<=a06);
  a08=casadi_fmax(a04,a03);
  a07=(a07?a08:0);
  a08=(a06<=a05);
  a09=casadi_fmin(a04,a03);
  a08=(a08?a09:0);
  a07=(a07+a08);
  a07=(a03-a07);
  res[0][1]=a07;
  a07=arg[4][9];
  a08=arg[1][2];
  a07=(a07*a08);
  a08=arg[0][2];
  a09=(a01<=a08);
  a10=casadi_fmax(a04,a07);
  a09=(a09?a10:0);
  a10=(a08<=a05);
  a11=casadi_fmin(a04,a07);
  a10=(a10?a11:0);
  a09=(a09+a10);
  a09=(a07-a09);
  res[0][2]=a09;
  a09=arg[4][10];
  a10=arg[1][3];
  a09=(a09*a10);
  a10=PMPM_R(6.);
  a11=arg[0][3];
  a12=(a10<=a11);
  a13=casadi_fmax(a04,a09);
  a12=(a12?a13:0);
  a13=-PMPM_R(6.);
  a14=(a11<=a13);
  a15=casadi_fmin(a04,a09);
  a14=(a14?a15:0);
  a12=(a12+a14);
  a12=(a09-a12);
  res[0][3]=a12;
  a12=arg[4][11];
  a14=arg[1][4];
  a12=(a12*a14);
  a14=arg[0][4];
  a15=(a10<=a14);
  a16=casadi_fmax(a04,a12);
  a15=(a15?a16:0);
  a16=(a14<=a13);
  a17=casadi_fmin(a04,a12);
  a16=(a16?a17:0);
  a15=(a15+a16);
  a15=(a12-a15);
  res[0][4]=a15;
  a15=PMPM_R(5.0000000000000001e-03);
  a00=(a15*a00);
  a00=(a00+a02);
  a00=casadi_fmax(a05,a00);
  a00=casadi_fmin(a01,a00);
  res[1][0]=a00;
  a03=(a15*a03);
  a03=(a03+a06);
  a03=casadi_fmax(a05,a03);
  a03=casadi_fmin(a01,a03);
  res[1][1]=a03;
  a07=(a15*a07);
  a07=(a07+a08);
  a05=casadi_fmax(a05,a07);
  a05=casadi_fmin(a01,a05);
  res[1][2]=a05;
  a09=(a15*a09);
  a09=(a09+a11);
  a09=casadi_fmax(a13,a09);
  a09=casadi_fmin(a10,a09);
  res[1][3]=a09;
  a12=(a15*a12);
  a12=(a12+a14);
  a13=casadi_fmax(a13,a12);
  a10=casadi_fmin(a10,a13);
  res[1][4]=a10;
  a10=arg[4][12];
  a13=arg[3][0];
  a10=(a10*a13);
  a13=PMPM_R(1.3999999999999999e+00);
  a12=arg[2][0];
  a14=(a13<=a12);
  a09=casadi_fmax(a04,a10);
  a14=(a14?a09:0);
  a09=(a12<=a01);
  a11=casadi_fmin(a04,a10);
  a09=(a09?a11:0);
  a14=(a14+a09);
  a14=(a10-a14);
  res[2][0]=a14;
  a14=arg[4][13];
  a09=arg[3][1];
  a14=(a14*a09);
  a09=arg[2][1];
  a11=(a13<=a09);
  a05=casadi_fmax(a04,a14);
  a11=(a11?a05:0);
  a05=(a09<=a01);
  a07=casadi_fmin(a04,a14);
  a05=(a05?a07:0);
  a11=(a11+a05);
  a11=(a14-a11);
  res[2][1]=a11;
  a11=arg[4][14];
  a05=arg[3][2];
  a11=(a11*a05);
  a05=arg[2][2];
  a07=(a13<=a05);
  a08=casadi_fmax(a04,a11);
  a07=(a07?a08:0);
  a08=(a05<=a01);
  a03=casadi_fmin(a04,a11);
  a08=(a08?a03:0);
  a07=(a07+a08);
  a07=(a11-a07);
  res[2][2]=a07;
  a07=arg[4][15];
  a08=arg[3][3];
  a07=(a07*a08);
  a08=arg[2][3];
  a03=(a13<=a08);
  a06=casadi_fmax(a04,a07);
  a03=(a03?a06:0);
  a06=(a08<=a01);
  a00=casadi_fmin(a04,a07);
  a06=(a06?a00:0);
  a03=(a03+a06);
  a03=(a07-a03);
  res[2][3]=a03;
  a03=arg[4][16];
  a06=arg[3][4];
  a03=(a03*a06);
  a06=arg[2][4];
  a00=(a13<=a06);
  a02=casadi_fmax(a04,a03);
  a00=(a00?a02:0);
  a02=(a06<=a01);
  a16=casadi_fmin(a04,a03);
  a02=(a02?a16:0);
  a00=(a00+a02);
  a00=(a03-a00);
  res[2][4]=a00;
  a00=arg[4][17];
  a02=arg[3][5];
  a00=(a00*a02);
  a02=arg[2][5];
  a16=(a13<=a02);
  a17=casadi_fmax(a04,a00);
  a16=(a16?a17:0);
  a17=(a02<=a01);
  a18=casadi_fmin(a04,a00);
  a17=(a17?a18:0);
  a16=(a16+a17);
  a16=(a00-a16);
  res[2][5]=a16;
  a16=arg[4][18];
  a17=arg[3][6];
  a16=(a16*a17);
  a17=PMPM_R(30.);
  a18=arg[2][6];
  a19=(a17<=a18);
  a20=casadi_fmax(a04,a16);
  a19=(a19?a20:0);
  a20=-PMPM_R(30.);
  a21=(a18<=a20);
  a22=casadi_fmin(a04,a16);
  a21=(a21?a22:0);
  a19=(a19+a21);
  a19=(a16-a19);
  res[2][6]=a19;
  a19=arg[4][19];
  a21=arg[3][7];
  a19=(a19*a21);
  a21=arg[2][7];
  a22=(a17<=a21);
  a23=casadi_fmax(a04,a19);
  a22=(a22?a23:0);
  a23=(a21<=a20);
  a24=casadi_fmin(a04,a19);
  a23=(a23?a24:0);
  a22=(a22+a23);
  a22=(a19-a22);
  res[2][7]=a22;
  a22=arg[4][20];
  a23=arg[3][8];
  a22=(a22*a23);
  a23=PMPM_R(300.);
  a24=arg[2][8];
  a25=(a23<=a24);
  a26=casadi_fmax(a04,a22);
  a25=(a25?a26:0);
  a26=-PMPM_R(300.);
  a27=(a24<=a26);
  a04=casadi_fmin(a04,a22);
  a27=(a27?a04:0);
  a25=(a25+a27);
  a25=(a22-a25);
  res[2][8]=a25;
  a10=(a15*a10);
  a10=(a10+a12);
  a10=casadi_fmax(a01,a10);
  a10=casadi_fmin(a13,a10);
  res[3][0]=a10;
  a14=(a15*a14);
  a14=(a14+a09);
  a14=casadi_fmax(a01,a14);
  a14=casadi_fmin(a13,a14);
  res[3][1]=a14;
  a11=(a15*a11);
  a11=(a11+a05);
  a11=casadi_fmax(a01,a11);
  a11=casadi_fmin(a13,a11);
  res[3][2]=a11;
  a07=(a15*a07);
  a07=(a07+a08);
  a07=casadi_fmax(a01,a07);
  a07=casadi_fmin(a13,a07);
  res[3][3]=a07;
  a03=(a15*a03);
  a03=(a03+a06);
  a03=casadi_fmax(a01,a03);
  a03=casadi_fmin(a13,a03);
  res[3][4]=a03;
  a00=(a15*a00);
  a00=(a00+a02);
  a01=casadi_fmax(a01,a00);
  a13=casadi_fmin(a13,a01);
  res[3][5]=a13;
  a16=(a15*a16);
  a16=(a16+a18);
  a16=casadi_fmax(a20,a16);
  a16=casadi_fmin(a17,a16);
  res[3][6]=a16;
  a19=(a15*a19);
  a19=(a19+a21);
  a20=casadi_fmax(a20,a19);
  a17=casadi_fmin(a17,a20);
  res[3][7]=a17;
  a15=(a15*a22);
  a15=(a15+a24);
  a26=casadi_fmax(a26,a15);
  a23=casadi_fmin(a23,a26);
  res[3][8]=a23;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_adapt(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_adapt_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_adapt_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_adapt_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_adapt_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_adapt_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_adapt_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_adapt_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_adapt_name_in(casadi_int i) {
  switch (i) {
    case 0: return "beta_p";
    case 1: return "sigma2";
    case 2: return "beta_tau";
    case 3: return "sigma3";
    case 4: return "design";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_adapt_name_out(casadi_int i) {
  switch (i) {
    case 0: return "beta_p_rate";
    case 1: return "beta_p_next";
    case 2: return "beta_tau_rate";
    case 3: return "beta_tau_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_adapt_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s2;
    case 3: return casadi_s2;
    case 4: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_adapt_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s2;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_adapt_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_adapt_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_observer:(xe[9],y[3],observer_gain[3])->(xe_next[9]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12;
  a00=PMPM_R(5.0000000000000001e-03);
  a01=arg[0][3];
  a02=(a00*a01);
  a03=arg[0][0];
  a02=(a02+a03);
  a03=PMPM_R(1.2500000000000001e-05);
  a04=arg[0][6];
  a05=(a03*a04);
  a02=(a02+a05);
  a05=arg[1][0];
  a05=(a05-a02);
  a06=arg[2][0];
  a07=(a05*a06);
  a02=(a02+a07);
  res[0][0]=a02;
  a02=arg[0][4];
  a07=(a00*a02);
  a08=arg[0][1];
  a07=(a07+a08);
  a08=arg[0][7];
  a09=(a03*a08);
  a07=(a07+a09);
  a09=arg[1][1];
  a09=(a09-a07);
  a10=(a09*a06);
  a07=(a07+a10);
  res[0][1]=a07;
  a07=arg[0][5];
  a10=(a00*a07);
  a11=arg[0][2];
  a10=(a10+a11);
  a11=arg[0][8];
  a03=(a03*a11);
  a10=(a10+a03);
  a03=arg[1][2];
  a03=(a03-a10);
  a06=(a03*a06);
  a10=(a10+a06);
  res[0][2]=a10;
  a10=arg[2][1];
  a06=(a05*a10);
  a12=(a00*a04);
  a12=(a12+a01);
  a06=(a06+a12);
  res[0][3]=a06;
  a06=(a09*a10);
  a12=(a00*a08);
  a12=(a12+a02);
  a06=(a06+a12);
  res[0][4]=a06;
  a10=(a03*a10);
  a00=(a00*a11);
  a00=(a00+a07);
  a10=(a10+a00);
  res[0][5]=a10;
  a10=arg[2][2];
  a05=(a05*a10);
  a05=(a05+a04);
  res[0][6]=a05;
  a09=(a09*a10);
  a09=(a09+a08);
  res[0][7]=a09;
  a03=(a03*a10);
  a03=(a03+a11);
  res[0][8]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_observer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_observer_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_observer_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_observer_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_observer_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_observer_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_observer_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_observer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_observer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "xe";
    case 1: return "y";
    case 2: return "observer_gain";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_observer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "xe_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_observer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_observer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_observer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_observer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_arc_step:(theta[3],theta_dot[3],theta_ddot[3],p[3],yd[2],yd_dot[2],yd_ddot[2],yd_dddot[2],beta_p[5],beta_tau[9],q_prev[3],adapt,design[35])->(u_in[3],u_out[3],beta_p_step[5],beta_tau_step[9],q_md[3],q_applied[3],z1[2],z2[2],z3[3],tau_d[3],x3[3],tau_dot_dc[3],tau_ds2[2],q_mds2[3]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125;
  a000=PMPM_R(1.);
  a001=PMPM_R(0.);
  a002=-PMPM_R(5.0000000000000000e-01);
  a003=PMPM_R(1.0000000000000001e-01);
  a004=PMPM_R(6.1232339957367663e-18);
  a005=arg[0][1];
  casadi_real pmpm_sc18; PMPM_SINCOS(a005, pmpm_sc18, a006);
  a007=arg[0][0];
  casadi_real pmpm_sc19; PMPM_SINCOS(a007, a008, pmpm_sc19);
  a009=(a006*a008);
  a010=(a003*a009);
  a011=pmpm_sc18;
  a012=(a004*a011);
  a010=(a010-a012);
  a012=(a004*a010);
  a013=PMPM_R(3.3000000000000002e-01);
  a014=(a008*a011);
  a015=arg[0][2];
  casadi_real pmpm_sc20; PMPM_SINCOS(a015, pmpm_sc20, a016);
  a017=(a014*a016);
  a018=pmpm_sc19;
  a015=pmpm_sc20;
  a019=(a018*a015);
  a017=(a017-a019);
  a019=(a003*a017);
  a020=(a006*a016);
  a021=(a004*a020);
  a019=(a019+a021);
  a021=(a013*a019);
  a012=(a012+a021);
  a021=PMPM_R(6.6000000000000003e-01);
  a022=(a021*a010);
  a023=PMPM_R(1.2890000000000001e-01);
  a022=(a022+a023);
  a024=-PMPM_R(2.0000000000000001e-01);
  a025=(a016*a018);
  a014=(a014*a015);
  a025=(a025+a014);
  a014=(a003*a025);
  a026=(a006*a015);
  a027=(a004*a026);
  a014=(a014+a027);
  a024=(a024*a014);
  a022=(a022+a024);
  a024=-PMPM_R(1.2246467991473533e-17);
  a024=(a024*a019);
  a022=(a022+a024);
  a024=pmpm_sqrt(a022);
  a027=(a012/a024);
  a028=(a027*a016);
  a029=-PMPM_R(1.0000000000000001e-01);
  a030=(a029*a010);
  a031=-PMPM_R(3.3000000000000002e-01);
  a032=(a031*a014);
  a030=(a030+a032);
  a032=(a030/a024);
  a033=(a032*a015);
  a028=(a028-a033);
  a033=casadi_sq(a028);
  a034=(a003*a033);
  a035=PMPM_R(2.9999999999999999e-02);
  a036=casadi_sq(a018);
  a036=(a035*a036);
  a034=(a034+a036);
  a036=-PMPM_R(5.0000000000000017e-02);
  a037=(a036*a017);
  a038=-PMPM_R(8.6602540378443865e-02);
  a039=(a038*a020);
  a037=(a037+a039);
  a039=(a013*a037);
  a040=(a036*a009);
  a041=(a038*a011);
  a040=(a040-a041);
  a041=(a038*a040);
  a039=(a039+a041);
  a041=PMPM_R(1.0000000000000003e-01);
  a042=(a036*a025);
  a043=(a038*a026);
  a042=(a042+a043);
  a041=(a041*a042);
  a041=(a041+a023);
  a043=PMPM_R(1.7320508075688773e-01);
  a043=(a043*a037);
  a041=(a041+a043);
  a043=(a021*a040);
  a041=(a041+a043);
  a043=pmpm_sqrt(a041);
  a044=(a039/a043);
  a045=(a044*a016);
  a046=PMPM_R(5.0000000000000017e-02);
  a047=(a046*a040);
  a048=(a031*a042);
  a047=(a047+a048);
  a048=(a047/a043);
  a049=(a048*a015);
  a045=(a045-a049);
  a049=casadi_sq(a045);
  a050=(a003*a049);
  a034=(a034+a050);
  a050=PMPM_R(8.6602540378443837e-02);
  a051=-PMPM_R(5.0000000000000044e-02);
  a009=(a051*a009);
  a052=(a050*a011);
  a009=(a009-a052);
  a052=(a050*a009);
  a017=(a051*a017);
  a053=(a050*a020);
  a017=(a017+a053);
  a053=(a013*a017);
  a052=(a052+a053);
  a053=PMPM_R(1.0000000000000009e-01);
  a025=(a051*a025);
  a054=(a050*a026);
  a025=(a025+a054);
  a053=(a053*a025);
  a053=(a053+a023);
  a021=(a021*a009);
  a053=(a053+a021);
  a021=-PMPM_R(1.7320508075688767e-01);
  a021=(a021*a017);
  a053=(a053+a021);
  a021=pmpm_sqrt(a053);
  a023=(a052/a021);
  a054=(a023*a016);
  a055=PMPM_R(5.0000000000000044e-02);
  a056=(a055*a009);
  a031=(a031*a025);
  a056=(a056+a031);
  a031=(a056/a021);
  a057=(a031*a015);
  a054=(a054-a057);
  a057=casadi_sq(a054);
  a058=(a003*a057);
  a034=(a034+a058);
  a058=PMPM_R(2.0000000000000000e-02);
  a059=casadi_sq(a008);
  a058=(a058*a059);
  a034=(a034+a058);
  a058=(a032*a020);
  a059=(a027*a026);
  a058=(a058+a059);
  a059=(a003*a019);
  a060=-PMPM_R(6.1232339957367663e-18);
  a061=(a060*a014);
  a059=(a059+a061);
  a061=(a059/a024);
  a062=(a061*a011);
  a058=(a058-a062);
  a062=casadi_sq(a058);
  a063=(a003*a062);
  a063=(a063+a035);
  a035=(a048*a020);
  a064=(a044*a026);
  a035=(a035+a064);
  a064=PMPM_R(8.6602540378443865e-02);
  a065=(a064*a042);
  a066=(a036*a037);
  a065=(a065+a066);
  a066=(a065/a043);
  a067=(a066*a011);
  a035=(a035-a067);
  a067=casadi_sq(a035);
  a068=(a003*a067);
  a063=(a063+a068);
  a068=(a031*a020);
  a069=(a023*a026);
  a068=(a068+a069);
  a069=-PMPM_R(8.6602540378443837e-02);
  a070=(a069*a025);
  a071=(a051*a017);
  a070=(a070+a071);
  a071=(a070/a021);
  a072=(a071*a011);
  a068=(a068-a072);
  a072=casadi_sq(a068);
  a073=(a003*a072);
  a063=(a063+a073);
  a073=(a063*a034);
  a074=(a003*a058);
  a075=(a028*a074);
  a076=(a003*a035);
  a077=(a045*a076);
  a075=(a075+a077);
  a077=(a003*a068);
  a078=(a054*a077);
  a075=(a075+a078);
  a078=casadi_sq(a075);
  a073=(a073-a078);
  a078=(a034/a073);
  a079=arg[1][0];
  a080=arg[5][0];
  a080=(a079-a080);
  a081=arg[4][0];
  a007=(a007-a081);
  a081=arg[12][0];
  a082=(a007*a081);
  a082=(a080+a082);
  a083=(a078*a082);
  a084=(a075/a073);
  a085=arg[1][1];
  a086=arg[5][1];
  a086=(a085-a086);
  a087=arg[4][1];
  a005=(a005-a087);
  a087=arg[12][1];
  a088=(a005*a087);
  a088=(a086+a088);
  a089=(a084*a088);
  a083=(a083-a089);
  a089=arg[12][21];
  a090=(a083/a089);
  a091=(a002*a090);
  a092=PMPM_R(9.4999999999999996e-01);
  a093=(a020*a079);
  a094=(a015*a085);
  a095=(a093-a094);
  a096=(a095*a020);
  a097=casadi_sq(a096);
  a098=PMPM_R(9.9999999999999995e-07);
  a097=(a097+a098);
  a097=pmpm_sqrt(a097);
  a099=(a092*a097);
  a100=PMPM_R(1.2012005999998500e+01);
  a101=arg[12][26];
  a100=(a100+a101);
  a099=(a099+a100);
  a100=(a026*a079);
  a101=(a016*a085);
  a102=(a100+a101);
  a103=(a102*a026);
  a104=casadi_sq(a103);
  a104=(a104+a098);
  a104=pmpm_sqrt(a104);
  a105=(a092*a104);
  a099=(a099+a105);
  a105=arg[1][2];
  a106=(a011*a079);
  a107=(a105-a106);
  a108=(a107*a011);
  a109=casadi_sq(a108);
  a109=(a109+a098);
  a109=pmpm_sqrt(a109);
  a110=(a092*a109);
  a099=(a099+a110);
  a091=(a091*a099);
  a006=(a006*a085);
  a110=-PMPM_R(2.);
  a106=(a110*a106);
  a106=(a106+a105);
  a106=(a006*a106);
  a111=arg[2][2];
  a111=(a011*a111);
  a106=(a106+a111);
  a111=arg[2][0];
  a112=casadi_sq(a011);
  a112=(a111*a112);
  a106=(a106-a112);
  a112=(a092*a108);
  a112=(a106*a112);
  a112=(a112/a109);
  a109=(a020*a015);
  a113=arg[2][1];
  a114=(a109*a113);
  a115=(a011*a085);
  a116=(a115*a016);
  a117=(a026*a105);
  a116=(a116+a117);
  a117=(a110*a093);
  a117=(a094+a117);
  a117=(a116*a117);
  a114=(a114-a117);
  a117=casadi_sq(a020);
  a117=(a117*a111);
  a114=(a114-a117);
  a117=(a016*a105);
  a118=(a020*a117);
  a118=(a118*a085);
  a114=(a114+a118);
  a118=(a092*a096);
  a118=(a114*a118);
  a118=(a118/a097);
  a097=(a020*a105);
  a115=(a115*a015);
  a097=(a097-a115);
  a115=(a110*a100);
  a115=(a115-a101);
  a115=(a097*a115);
  a119=(a026*a016);
  a120=(a119*a113);
  a115=(a115-a120);
  a120=casadi_sq(a026);
  a120=(a120*a111);
  a115=(a115-a120);
  a120=(a015*a105);
  a121=(a026*a120);
  a121=(a121*a085);
  a115=(a115+a121);
  a121=(a092*a103);
  a121=(a115*a121);
  a121=(a121/a104);
  a118=(a118+a121);
  a112=(a112-a118);
  a091=(a091*a112);
  a112=arg[6][0];
  a118=(a111-a112);
  a080=(a080*a081);
  a121=(a118+a080);
  a104=(a014*a095);
  a122=(a019*a102);
  a104=(a104-a122);
  a122=(a104/a024);
  a123=(a029*a122);
  a124=(a013/a024);
  a104=(a104*a124);
  a029=(a029/a024);
  a019=(a019*a107);
  a125=(a010*a095);
  a019=(a019-a125);
  a029=(a029*a019);
  a104=(a104+a029);
  a029=(a060/a024);
  a010=(a010*a102);
  a014=(a014*a107);
  a010=(a010-a014);
  a029=(a029*a010);
  a104=(a104+a029);
  a104=(a104/a022);
  a030=(a104*a030);
  a123=(a123-a030);
  a030=(a124*a019);
  a123=(a123-a030);
  a030=(a123*a020);
  a004=(a004*a122);
  a012=(a104*a012);
  a004=(a004-a012);
  a124=(a124*a010);
  a004=(a004+a124);
  a124=(a004*a026);
  a030=(a030+a124);
  a010=(a003*a010);
  a010=(a010/a024);
  a104=(a104*a059);
  a010=(a010-a104);
  a060=(a060*a019);
  a060=(a060/a024);
  a010=(a010+a060);
  a010=(a010*a011);
  a030=(a030-a010);
  a010=(a032*a116);
  a030=(a030-a010);
  a010=(a027*a097);
  a030=(a030+a010);
  a010=(a061*a006);
  a030=(a030-a010);
  a010=PMPM_R(2.0000000000000001e-01);
  a060=(a010*a058);
  a060=(a030*a060);
  a019=(a042*a095);
  a104=(a037*a102);
  a019=(a019-a104);
  a104=(a019/a043);
  a059=(a046*a104);
  a046=(a046/a043);
  a037=(a037*a107);
  a124=(a040*a095);
  a037=(a037-a124);
  a046=(a046*a037);
  a124=(a064/a043);
  a040=(a040*a102);
  a042=(a042*a107);
  a040=(a040-a042);
  a124=(a124*a040);
  a046=(a046+a124);
  a124=(a013/a043);
  a019=(a019*a124);
  a046=(a046+a019);
  a046=(a046/a041);
  a047=(a046*a047);
  a059=(a059-a047);
  a047=(a124*a037);
  a059=(a059-a047);
  a047=(a059*a020);
  a038=(a038*a104);
  a039=(a046*a039);
  a038=(a038-a039);
  a124=(a124*a040);
  a038=(a038+a124);
  a124=(a038*a026);
  a047=(a047+a124);
  a064=(a064*a037);
  a064=(a064/a043);
  a046=(a046*a065);
  a064=(a064-a046);
  a036=(a036*a040);
  a036=(a036/a043);
  a064=(a064+a036);
  a064=(a064*a011);
  a047=(a047-a064);
  a064=(a048*a116);
  a047=(a047-a064);
  a064=(a044*a097);
  a047=(a047+a064);
  a064=(a066*a006);
  a047=(a047-a064);
  a064=(a010*a035);
  a064=(a047*a064);
  a060=(a060+a064);
  a064=(a025*a095);
  a036=(a017*a102);
  a064=(a064-a036);
  a036=(a064/a021);
  a040=(a055*a036);
  a055=(a055/a021);
  a017=(a017*a107);
  a046=(a009*a095);
  a017=(a017-a046);
  a055=(a055*a017);
  a013=(a013/a021);
  a064=(a064*a013);
  a055=(a055+a064);
  a064=(a069/a021);
  a009=(a009*a102);
  a025=(a025*a107);
  a009=(a009-a025);
  a064=(a064*a009);
  a055=(a055+a064);
  a055=(a055/a053);
  a056=(a055*a056);
  a040=(a040-a056);
  a056=(a013*a017);
  a040=(a040-a056);
  a020=(a040*a020);
  a050=(a050*a036);
  a052=(a055*a052);
  a050=(a050-a052);
  a013=(a013*a009);
  a050=(a050+a013);
  a026=(a050*a026);
  a020=(a020+a026);
  a069=(a069*a017);
  a069=(a069/a021);
  a055=(a055*a070);
  a069=(a069-a055);
  a051=(a051*a009);
  a051=(a051/a021);
  a069=(a069+a051);
  a069=(a069*a011);
  a020=(a020-a069);
  a069=(a031*a116);
  a020=(a020-a069);
  a069=(a023*a097);
  a020=(a020+a069);
  a006=(a071*a006);
  a020=(a020-a006);
  a006=(a010*a068);
  a006=(a020*a006);
  a060=(a060+a006);
  a006=(a083*a060);
  a006=(a121-a006);
  a073=(a063/a073);
  a069=(a073*a088);
  a011=(a084*a082);
  a069=(a069-a011);
  a004=(a004*a016);
  a123=(a123*a015);
  a004=(a004-a123);
  a032=(a032*a117);
  a004=(a004-a032);
  a027=(a027*a120);
  a004=(a004-a027);
  a074=(a004*a074);
  a038=(a038*a016);
  a059=(a059*a015);
  a038=(a038-a059);
  a048=(a048*a117);
  a038=(a038-a048);
  a044=(a044*a120);
  a038=(a038-a044);
  a076=(a038*a076);
  a074=(a074+a076);
  a050=(a050*a016);
  a040=(a040*a015);
  a050=(a050-a040);
  a031=(a031*a117);
  a050=(a050-a031);
  a023=(a023*a120);
  a050=(a050-a023);
  a077=(a050*a077);
  a074=(a074+a077);
  a077=(a003*a028);
  a077=(a030*a077);
  a074=(a074+a077);
  a077=(a003*a045);
  a077=(a047*a077);
  a074=(a074+a077);
  a003=(a003*a054);
  a003=(a020*a003);
  a074=(a074+a003);
  a003=(a069*a074);
  a006=(a006-a003);
  a078=(a006*a078);
  a003=arg[6][1];
  a077=(a113-a003);
  a086=(a086*a087);
  a023=(a077+a086);
  a031=(a083*a074);
  a031=(a023-a031);
  a040=(a010*a028);
  a040=(a004*a040);
  a076=PMPM_R(5.9999999999999998e-02);
  a076=(a076*a018);
  a044=(a008*a079);
  a076=(a076*a044);
  a040=(a040-a076);
  a076=(a010*a045);
  a076=(a038*a076);
  a040=(a040+a076);
  a010=(a010*a054);
  a010=(a050*a010);
  a040=(a040+a010);
  a010=PMPM_R(4.0000000000000001e-02);
  a010=(a010*a008);
  a018=(a018*a079);
  a010=(a010*a018);
  a040=(a040+a010);
  a010=(a069*a040);
  a031=(a031-a010);
  a010=(a031*a084);
  a078=(a078-a010);
  a010=PMPM_R(2.5000000000000000e-01);
  a099=casadi_sq(a099);
  a099=(a010*a099);
  a089=(a099/a089);
  a078=(a078*a089);
  a091=(a091-a078);
  a078=PMPM_R(6.);
  a089=arg[8][3];
  a018=(a078<=a089);
  a008=arg[11][0];
  a076=arg[12][10];
  a076=(a008*a076);
  a076=(a083*a076);
  a044=(-a076);
  a048=casadi_fmax(a001,a044);
  a018=(a018?a048:0);
  a048=-PMPM_R(6.);
  a059=(a089<=a048);
  a044=casadi_fmin(a001,a044);
  a059=(a059?a044:0);
  a018=(a018+a059);
  a018=(a018+a076);
  a091=(a091-a018);
  a018=arg[7][0];
  a118=(a118*a081);
  a018=(a018-a118);
  a118=arg[12][2];
  a121=(a121*a118);
  a018=(a018-a121);
  a121=(a063*a018);
  a091=(a091+a121);
  a121=arg[7][1];
  a077=(a077*a087);
  a121=(a121-a077);
  a077=arg[12][3];
  a023=(a023*a077);
  a121=(a121-a023);
  a023=(a075*a121);
  a091=(a091+a023);
  a112=(a112-a080);
  a118=(a082*a118);
  a112=(a112-a118);
  a060=(a060*a112);
  a091=(a091+a060);
  a003=(a003-a086);
  a077=(a088*a077);
  a003=(a003-a077);
  a077=(a074*a003);
  a091=(a091+a077);
  a077=arg[8][0];
  a114=(a114*a077);
  a091=(a091-a114);
  a114=arg[8][1];
  a115=(a115*a114);
  a091=(a091-a115);
  a115=arg[8][2];
  a106=(a106*a115);
  a091=(a091-a106);
  a095=(a095*a015);
  a106=(a069*a095);
  a086=(a083*a096);
  a106=(a106-a086);
  a086=arg[12][7];
  a086=(a008*a086);
  a106=(a106*a086);
  a086=(a000<=a077);
  a060=casadi_fmax(a001,a106);
  a086=(a086?a060:0);
  a060=PMPM_R(5.0000000000000003e-02);
  a118=(a077<=a060);
  a080=casadi_fmin(a001,a106);
  a118=(a118?a080:0);
  a086=(a086+a118);
  a086=(a106-a086);
  a118=(a086*a096);
  a091=(a091+a118);
  a118=(a000<=a114);
  a080=(a083*a103);
  a102=(a102*a016);
  a023=(a069*a102);
  a080=(a080+a023);
  a023=arg[12][8];
  a023=(a008*a023);
  a080=(a080*a023);
  a023=(-a080);
  a087=casadi_fmax(a001,a023);
  a118=(a118?a087:0);
  a087=(a114<=a060);
  a023=casadi_fmin(a001,a023);
  a087=(a087?a023:0);
  a118=(a118+a087);
  a118=(a118+a080);
  a087=(a118*a103);
  a091=(a091-a087);
  a087=(a083*a108);
  a023=arg[12][9];
  a023=(a008*a023);
  a087=(a087*a023);
  a023=(a000<=a115);
  a081=casadi_fmax(a001,a087);
  a023=(a023?a081:0);
  a060=(a115<=a060);
  a081=casadi_fmin(a001,a087);
  a060=(a060?a081:0);
  a023=(a023+a060);
  a023=(a087-a023);
  a023=(a023*a108);
  a091=(a091-a023);
  a023=-PMPM_R(2.5000000000000000e-01);
  a060=PMPM_R(8473.);
  a081=PMPM_R(3.3333333333333335e+00);
  a059=PMPM_R(3.5999999999999999e-01);
  a024=(a059-a024);
  a044=(a081*a024);
  a027=casadi_sq(a044);
  a027=(a060*a027);
  a032=-PMPM_R(2.9500000000000000e+01);
  a027=(a027+a032);
  a123=-PMPM_R(10440.);
  a011=(a123*a024);
  a027=(a027+a011);
  a011=PMPM_R(4.2700000000000004e-03);
  a044=(a000-a044);
  a051=casadi_sq(a044);
  a009=(a011*a051);
  a055=-PMPM_R(1.6999999999999999e-03);
  a009=(a009+a055);
  a070=arg[3][0];
  a017=(a009*a070);
  a027=(a027+a017);
  a017=(a058*a027);
  a043=(a059-a043);
  a026=(a081*a043);
  a013=casadi_sq(a026);
  a013=(a060*a013);
  a013=(a013+a032);
  a052=(a123*a043);
  a013=(a013+a052);
  a026=(a000-a026);
  a052=casadi_sq(a026);
  a036=(a011*a052);
  a036=(a036+a055);
  a056=arg[3][1];
  a053=(a036*a056);
  a013=(a013+a053);
  a053=(a035*a013);
  a017=(a017+a053);
  a059=(a059-a021);
  a081=(a081*a059);
  a021=casadi_sq(a081);
  a060=(a060*a021);
  a060=(a060+a032);
  a032=(a123*a059);
  a060=(a060+a032);
  a081=(a000-a081);
  a032=casadi_sq(a081);
  a011=(a011*a032);
  a011=(a011+a055);
  a055=arg[3][2];
  a021=(a011*a055);
  a060=(a060+a021);
  a021=(a068*a060);
  a017=(a017+a021);
  a090=(a090*a099);
  a099=(a089-a090);
  a063=(a063*a112);
  a099=(a099+a063);
  a063=(a075*a003);
  a099=(a099+a063);
  a096=(a096*a077);
  a099=(a099+a096);
  a103=(a103*a114);
  a099=(a099+a103);
  a108=(a108*a115);
  a099=(a099-a108);
  a108=(a017-a099);
  a103=(a023*a108);
  a096=PMPM_R(3.9999999999999991e-01);
  a063=(a058*a079);
  a061=(a061*a105);
  a063=(a063+a061);
  a061=(a028*a085);
  a063=(a063+a061);
  a061=PMPM_R(4.9377420114420289e-03);
  a021=(a061*a051);
  a053=-PMPM_R(1.9600732691729887e-03);
  a021=(a021+a053);
  a021=(a063*a021);
  a064=PMPM_R(5.8802198075189657e-04);
  a025=(a064*a044);
  a107=-PMPM_R(8.3972065213075830e-01);
  a051=(a107*a051);
  a051=(a051+a000);
  a025=(a025*a051);
  a051=PMPM_R(1.0000000000000001e-05);
  a025=(a025+a051);
  a021=(a021/a025);
  a046=PMPM_R(101325.);
  a065=(a046+a070);
  a021=(a021*a065);
  a021=(a021*a009);
  a037=(a021*a058);
  a124=casadi_sq(a037);
  a124=(a124+a098);
  a124=pmpm_sqrt(a124);
  a124=(a096*a124);
  a039=PMPM_R(6.0660029999992510e+01);
  a104=arg[12][28];
  a104=(a039+a104);
  a124=(a124+a104);
  a104=(a035*a079);
  a066=(a066*a105);
  a104=(a104+a066);
  a066=(a045*a085);
  a104=(a104+a066);
  a066=(a061*a052);
  a066=(a066+a053);
  a066=(a104*a066);
  a041=(a064*a026);
  a052=(a107*a052);
  a052=(a052+a000);
  a041=(a041*a052);
  a041=(a041+a051);
  a066=(a066/a041);
  a052=(a046+a056);
  a066=(a066*a052);
  a066=(a066*a036);
  a019=(a066*a035);
  a042=casadi_sq(a019);
  a042=(a042+a098);
  a042=pmpm_sqrt(a042);
  a042=(a096*a042);
  a124=(a124+a042);
  a042=(a068*a079);
  a071=(a071*a105);
  a042=(a042+a071);
  a085=(a054*a085);
  a042=(a042+a085);
  a061=(a061*a032);
  a061=(a061+a053);
  a061=(a042*a061);
  a064=(a064*a081);
  a107=(a107*a032);
  a107=(a107+a000);
  a064=(a064*a107);
  a064=(a064+a051);
  a061=(a061/a064);
  a051=(a046+a055);
  a061=(a061*a051);
  a061=(a061*a011);
  a107=(a061*a068);
  a032=casadi_sq(a107);
  a032=(a032+a098);
  a032=pmpm_sqrt(a032);
  a032=(a096*a032);
  a124=(a124+a032);
  a032=PMPM_R(1.6949202722427024e-05);
  a053=PMPM_R(8.4134049999999988e+04);
  a025=(a053/a025);
  a085=casadi_sq(a025);
  a071=casadi_sq(a009);
  a085=(a085*a071);
  a071=(a032*a085);
  a062=(a062*a071);
  a062=(a062+a098);
  a062=pmpm_sqrt(a062);
  a062=(a096*a062);
  a124=(a124+a062);
  a041=(a053/a041);
  a062=casadi_sq(a041);
  a105=casadi_sq(a036);
  a062=(a062*a105);
  a105=(a032*a062);
  a067=(a067*a105);
  a067=(a067+a098);
  a067=pmpm_sqrt(a067);
  a067=(a096*a067);
  a124=(a124+a067);
  a053=(a053/a064);
  a064=casadi_sq(a053);
  a067=casadi_sq(a011);
  a064=(a064*a067);
  a032=(a032*a064);
  a072=(a072*a032);
  a072=(a072+a098);
  a072=pmpm_sqrt(a072);
  a072=(a096*a072);
  a124=(a124+a072);
  a124=casadi_sq(a124);
  a103=(a103*a124);
  a124=arg[12][23];
  a103=(a103/a124);
  a124=(a091+a103);
  a072=arg[9][6];
  a124=(a124-a072);
  a030=(a030*a027);
  a047=(a047*a013);
  a030=(a030+a047);
  a020=(a020*a060);
  a030=(a030+a020);
  a020=PMPM_R(1.8828888888888891e+05);
  a024=(a020*a024);
  a024=(a024+a123);
  a047=-PMPM_R(2.8466666666666671e-02);
  a044=(a047*a044);
  a044=(a044*a070);
  a024=(a024+a044);
  a063=(a063*a024);
  a024=(a063*a058);
  a030=(a030+a024);
  a043=(a020*a043);
  a043=(a043+a123);
  a026=(a047*a026);
  a026=(a026*a056);
  a043=(a043+a026);
  a104=(a104*a043);
  a043=(a104*a035);
  a030=(a030+a043);
  a020=(a020*a059);
  a020=(a020+a123);
  a047=(a047*a081);
  a047=(a047*a055);
  a020=(a020+a047);
  a042=(a042*a020);
  a020=(a042*a068);
  a030=(a030+a020);
  a124=(a124-a030);
  a124=(a124-a083);
  a083=arg[9][0];
  a030=(a037*a083);
  a124=(a124+a030);
  a030=arg[9][1];
  a020=(a019*a030);
  a124=(a124+a020);
  a020=arg[9][2];
  a047=(a107*a020);
  a124=(a124+a047);
  a047=arg[12][4];
  a047=(a108*a047);
  a124=(a124-a047);
  a047=-PMPM_R(3.3333333333333331e-01);
  a055=(a047*a054);
  a081=PMPM_R(3.3333333333333331e-01);
  a123=(a081*a045);
  a059=(a055+a123);
  a043=(a059*a058);
  a026=(a081*a028);
  a055=(a026+a055);
  a056=(a055*a035);
  a043=(a043-a056);
  a026=(a026-a123);
  a123=(a026*a068);
  a043=(a043+a123);
  a059=(a059/a043);
  a059=(a124*a059);
  a123=arg[12][22];
  a056=(a069/a123);
  a002=(a002*a056);
  a024=casadi_sq(a095);
  a024=(a024+a098);
  a024=pmpm_sqrt(a024);
  a044=(a092*a024);
  a070=PMPM_R(1.2012955999998500e+01);
  a067=arg[12][27];
  a070=(a070+a067);
  a044=(a044+a070);
  a070=casadi_sq(a102);
  a070=(a070+a098);
  a070=pmpm_sqrt(a070);
  a067=(a092*a070);
  a044=(a044+a067);
  a002=(a002*a044);
  a094=(a110*a094);
  a093=(a093+a094);
  a093=(a093*a117);
  a109=(a109*a111);
  a093=(a093+a109);
  a109=casadi_sq(a015);
  a109=(a113*a109);
  a093=(a093-a109);
  a116=(a116*a015);
  a116=(a116*a079);
  a093=(a093-a116);
  a116=(a092*a095);
  a116=(a093*a116);
  a116=(a116/a024);
  a110=(a110*a101);
  a110=(a110-a100);
  a110=(a110*a120);
  a119=(a119*a111);
  a110=(a110+a119);
  a119=casadi_sq(a016);
  a113=(a113*a119);
  a110=(a110+a113);
  a097=(a097*a016);
  a097=(a097*a079);
  a110=(a110+a097);
  a092=(a092*a102);
  a092=(a110*a092);
  a092=(a092/a070);
  a116=(a116+a092);
  a002=(a002*a116);
  a031=(a031*a073);
  a006=(a006*a084);
  a031=(a031-a006);
  a044=casadi_sq(a044);
  a010=(a010*a044);
  a123=(a010/a123);
  a031=(a031*a123);
  a002=(a002-a031);
  a031=arg[8][4];
  a078=(a078<=a031);
  a123=arg[12][11];
  a123=(a008*a123);
  a123=(a069*a123);
  a044=(-a123);
  a006=casadi_fmax(a001,a044);
  a078=(a078?a006:0);
  a048=(a031<=a048);
  a044=casadi_fmin(a001,a044);
  a048=(a048?a044:0);
  a078=(a078+a048);
  a078=(a078+a123);
  a002=(a002-a078);
  a018=(a075*a018);
  a002=(a002+a018);
  a121=(a034*a121);
  a002=(a002+a121);
  a074=(a074*a112);
  a002=(a002+a074);
  a040=(a040*a003);
  a002=(a002+a040);
  a093=(a093*a077);
  a002=(a002-a093);
  a110=(a110*a114);
  a002=(a002+a110);
  a086=(a086*a095);
  a002=(a002-a086);
  a118=(a118*a102);
  a002=(a002-a118);
  a118=(a028*a027);
  a086=(a045*a013);
  a118=(a118+a086);
  a086=(a054*a060);
  a118=(a118+a086);
  a056=(a056*a010);
  a010=(a031-a056);
  a075=(a075*a112);
  a010=(a010+a075);
  a034=(a034*a003);
  a010=(a010+a034);
  a095=(a095*a077);
  a010=(a010-a095);
  a102=(a102*a114);
  a010=(a010+a102);
  a102=(a118-a010);
  a095=(a023*a102);
  a034=(a021*a028);
  a003=casadi_sq(a034);
  a003=(a003+a098);
  a003=pmpm_sqrt(a003);
  a003=(a096*a003);
  a075=arg[12][29];
  a039=(a039+a075);
  a003=(a003+a039);
  a039=(a066*a045);
  a075=casadi_sq(a039);
  a075=(a075+a098);
  a075=pmpm_sqrt(a075);
  a075=(a096*a075);
  a003=(a003+a075);
  a075=(a061*a054);
  a112=casadi_sq(a075);
  a112=(a112+a098);
  a112=pmpm_sqrt(a112);
  a112=(a096*a112);
  a003=(a003+a112);
  a033=(a033*a071);
  a033=(a033+a098);
  a033=pmpm_sqrt(a033);
  a033=(a096*a033);
  a003=(a003+a033);
  a049=(a049*a105);
  a049=(a049+a098);
  a049=pmpm_sqrt(a049);
  a049=(a096*a049);
  a003=(a003+a049);
  a057=(a057*a032);
  a057=(a057+a098);
  a057=pmpm_sqrt(a057);
  a057=(a096*a057);
  a003=(a003+a057);
  a003=casadi_sq(a003);
  a095=(a095*a003);
  a003=arg[12][24];
  a095=(a095/a003);
  a003=(a002+a095);
  a057=arg[9][7];
  a003=(a003-a057);
  a004=(a004*a027);
  a038=(a038*a013);
  a004=(a004+a038);
  a050=(a050*a060);
  a004=(a004+a050);
  a050=(a063*a028);
  a004=(a004+a050);
  a050=(a104*a045);
  a004=(a004+a050);
  a050=(a042*a054);
  a004=(a004+a050);
  a003=(a003-a004);
  a003=(a003-a069);
  a069=(a034*a083);
  a003=(a003+a069);
  a069=(a039*a030);
  a003=(a003+a069);
  a069=(a075*a020);
  a003=(a003+a069);
  a069=arg[12][5];
  a069=(a102*a069);
  a003=(a003-a069);
  a069=(a047*a068);
  a004=(a081*a035);
  a050=(a069+a004);
  a050=(a050/a043);
  a050=(a003*a050);
  a059=(a059-a050);
  a050=(a035*a054);
  a038=(a045*a068);
  a050=(a050-a038);
  a050=(a050/a043);
  a021=(a047*a021);
  a038=casadi_sq(a021);
  a038=(a038+a098);
  a038=pmpm_sqrt(a038);
  a038=(a096*a038);
  a032=PMPM_R(6.0012029999992501e+02);
  a049=arg[12][30];
  a032=(a032+a049);
  a038=(a038+a032);
  a066=(a047*a066);
  a032=casadi_sq(a066);
  a032=(a032+a098);
  a032=pmpm_sqrt(a032);
  a032=(a096*a032);
  a038=(a038+a032);
  a047=(a047*a061);
  a061=casadi_sq(a047);
  a061=(a061+a098);
  a061=pmpm_sqrt(a061);
  a061=(a096*a061);
  a038=(a038+a061);
  a061=PMPM_R(1.8832447469363360e-06);
  a085=(a061*a085);
  a085=(a085+a098);
  a085=pmpm_sqrt(a085);
  a085=(a096*a085);
  a038=(a038+a085);
  a062=(a061*a062);
  a062=(a062+a098);
  a062=pmpm_sqrt(a062);
  a062=(a096*a062);
  a038=(a038+a062);
  a061=(a061*a064);
  a061=(a061+a098);
  a061=pmpm_sqrt(a061);
  a096=(a096*a061);
  a038=(a038+a096);
  a038=casadi_sq(a038);
  a027=(a081*a027);
  a013=(a081*a013);
  a027=(a027+a013);
  a060=(a081*a060);
  a027=(a027+a060);
  a060=-PMPM_R(150.);
  a060=(a027+a060);
  a023=(a023*a060);
  a038=(a038*a023);
  a023=arg[12][25];
  a038=(a038/a023);
  a023=arg[9][8];
  a013=(a038-a023);
  a063=(a081*a063);
  a104=(a081*a104);
  a063=(a063+a104);
  a042=(a081*a042);
  a063=(a063+a042);
  a013=(a013-a063);
  a063=(a021*a083);
  a013=(a013-a063);
  a063=(a066*a030);
  a013=(a013-a063);
  a063=(a047*a020);
  a013=(a013-a063);
  a063=arg[12][6];
  a063=(a060*a063);
  a013=(a013-a063);
  a050=(a050*a013);
  a059=(a059+a050);
  a059=(a059/a025);
  a059=(a059/a009);
  a050=arg[9][3];
  a059=(a059/a050);
  a063=PMPM_R(4.1169409423049810e-06);
  a042=PMPM_R(1.7521702631525972e-07);
  a104=PMPM_R(5.2828178771717416e-01);
  a096=(a001<a059);
  a061=(a096?a065:0);
  a098=(!a096);
  a064=(a098?a046:0);
  a061=(a061+a064);
  a064=PMPM_R(581325.);
  a096=(a096?a064:0);
  a098=(a098?a065:0);
  a096=(a096+a098);
  a061=(a061/a096);
  a061=casadi_fmax(a104,a061);
  a061=casadi_fmin(a000,a061);
  a098=PMPM_R(7.1428571428571430e-01);
  a065=pmpm_pow(a061,a098);
  a061=(a061/a065);
  a061=(a000-a061);
  a061=pmpm_sqrt(a061);
  a062=PMPM_R(1.5617376188860607e-01);
  a065=(a062*a065);
  a061=(a061*a065);
  a061=(a042*a061);
  a061=(a061*a096);
  a061=casadi_fmax(a063,a061);
  a096=(a059/a061);
  a065=casadi_fmax(a001,a096);
  a065=casadi_fmin(a000,a065);
  res[0][0]=a065;
  a085=(a081*a058);
  a069=(a069+a085);
  a069=(a069/a043);
  a069=(a003*a069);
  a055=(a055/a043);
  a055=(a124*a055);
  a069=(a069-a055);
  a055=(a028*a068);
  a032=(a058*a054);
  a055=(a055-a032);
  a055=(a055/a043);
  a055=(a055*a013);
  a069=(a069+a055);
  a069=(a069/a041);
  a069=(a069/a036);
  a055=arg[9][4];
  a069=(a069/a055);
  a032=(a001<a069);
  a049=(a032?a052:0);
  a105=(!a032);
  a033=(a105?a046:0);
  a049=(a049+a033);
  a032=(a032?a064:0);
  a105=(a105?a052:0);
  a032=(a032+a105);
  a049=(a049/a032);
  a049=casadi_fmax(a104,a049);
  a049=casadi_fmin(a000,a049);
  a105=pmpm_pow(a049,a098);
  a049=(a049/a105);
  a049=(a000-a049);
  a049=pmpm_sqrt(a049);
  a105=(a062*a105);
  a049=(a049*a105);
  a049=(a042*a049);
  a049=(a049*a032);
  a049=casadi_fmax(a063,a049);
  a032=(a069/a049);
  a105=casadi_fmax(a001,a032);
  a105=casadi_fmin(a000,a105);
  res[0][1]=a105;
  a026=(a026/a043);
  a124=(a124*a026);
  a004=(a004-a085);
  a004=(a004/a043);
  a003=(a003*a004);
  a124=(a124+a003);
  a003=(a058*a045);
  a004=(a028*a035);
  a003=(a003-a004);
  a003=(a003/a043);
  a003=(a003*a013);
  a124=(a124+a003);
  a124=(a124/a053);
  a124=(a124/a011);
  a003=arg[9][5];
  a124=(a124/a003);
  a013=(a001<a124);
  a043=(a013?a051:0);
  a004=(!a013);
  a046=(a004?a046:0);
  a043=(a043+a046);
  a013=(a013?a064:0);
  a004=(a004?a051:0);
  a013=(a013+a004);
  a043=(a043/a013);
  a104=casadi_fmax(a104,a043);
  a104=casadi_fmin(a000,a104);
  a098=pmpm_pow(a104,a098);
  a104=(a104/a098);
  a104=(a000-a104);
  a104=pmpm_sqrt(a104);
  a062=(a062*a098);
  a104=(a104*a062);
  a042=(a042*a104);
  a042=(a042*a013);
  a063=casadi_fmax(a063,a042);
  a042=(a124/a063);
  a013=casadi_fmax(a001,a042);
  a013=casadi_fmin(a000,a013);
  res[0][2]=a013;
  a096=(-a096);
  a096=casadi_fmax(a001,a096);
  a096=casadi_fmin(a000,a096);
  res[1][0]=a096;
  a032=(-a032);
  a032=casadi_fmax(a001,a032);
  a032=casadi_fmin(a000,a032);
  res[1][1]=a032;
  a042=(-a042);
  a042=casadi_fmax(a001,a042);
  a000=casadi_fmin(a000,a042);
  res[1][2]=a000;
  a042=PMPM_R(5.0000000000000001e-03);
  a106=(a042*a106);
  a106=(a106+a077);
  res[2][0]=a106;
  a080=(a042*a080);
  a114=(a114-a080);
  res[2][1]=a114;
  a087=(a042*a087);
  a087=(a087+a115);
  res[2][2]=a087;
  a076=(a042*a076);
  a089=(a089-a076);
  res[2][3]=a089;
  a123=(a042*a123);
  a031=(a031-a123);
  res[2][4]=a031;
  a021=(a021*a060);
  a037=(a108*a037);
  a034=(a102*a034);
  a037=(a037+a034);
  a021=(a021-a037);
  a042=(a042*a008);
  a008=arg[12][12];
  a008=(a042*a008);
  a021=(a021*a008);
  a021=(a021+a083);
  res[3][0]=a021;
  a066=(a066*a060);
  a019=(a108*a019);
  a039=(a102*a039);
  a019=(a019+a039);
  a066=(a066-a019);
  a019=arg[12][13];
  a019=(a042*a019);
  a066=(a066*a019);
  a066=(a066+a030);
  res[3][1]=a066;
  a047=(a047*a060);
  a107=(a108*a107);
  a075=(a102*a075);
  a107=(a107+a075);
  a047=(a047-a107);
  a107=arg[12][14];
  a107=(a042*a107);
  a047=(a047*a107);
  a047=(a047+a020);
  res[3][2]=a047;
  a025=(a025*a009);
  a009=arg[10][0];
  a025=(a025*a009);
  a058=(a058*a025);
  a058=(a108*a058);
  a028=(a028*a025);
  a028=(a102*a028);
  a058=(a058+a028);
  a025=(a081*a025);
  a025=(a060*a025);
  a058=(a058+a025);
  a025=arg[12][15];
  a025=(a042*a025);
  a058=(a058*a025);
  a058=(a058+a050);
  res[3][3]=a058;
  a041=(a041*a036);
  a036=arg[10][1];
  a041=(a041*a036);
  a035=(a035*a041);
  a035=(a108*a035);
  a045=(a045*a041);
  a045=(a102*a045);
  a035=(a035+a045);
  a041=(a081*a041);
  a041=(a060*a041);
  a035=(a035+a041);
  a041=arg[12][16];
  a041=(a042*a041);
  a035=(a035*a041);
  a035=(a035+a055);
  res[3][4]=a035;
  a053=(a053*a011);
  a011=arg[10][2];
  a053=(a053*a011);
  a068=(a068*a053);
  a068=(a108*a068);
  a054=(a054*a053);
  a054=(a102*a054);
  a068=(a068+a054);
  a081=(a081*a053);
  a081=(a060*a081);
  a068=(a068+a081);
  a081=arg[12][17];
  a081=(a042*a081);
  a068=(a068*a081);
  a068=(a068+a003);
  res[3][5]=a068;
  a068=arg[12][18];
  a068=(a042*a068);
  a068=(a108*a068);
  a068=(a068+a072);
  res[3][6]=a068;
  a068=arg[12][19];
  a068=(a042*a068);
  a068=(a102*a068);
  a068=(a068+a057);
  res[3][7]=a068;
  a068=arg[12][20];
  a042=(a042*a068);
  a042=(a060*a042);
  a042=(a042+a023);
  res[3][8]=a042;
  res[4][0]=a059;
  res[4][1]=a069;
  res[4][2]=a124;
  a065=(a065-a096);
  a065=(a065*a061);
  res[5][0]=a065;
  a105=(a105-a032);
  a105=(a105*a049);
  res[5][1]=a105;
  a013=(a013-a000);
  a013=(a013*a063);
  res[5][2]=a013;
  res[6][0]=a007;
  res[6][1]=a005;
  res[7][0]=a082;
  res[7][1]=a088;
  res[8][0]=a108;
  res[8][1]=a102;
  res[8][2]=a060;
  res[9][0]=a099;
  res[9][1]=a010;
  a010=PMPM_R(150.);
  res[9][2]=a010;
  res[10][0]=a017;
  res[10][1]=a118;
  res[10][2]=a027;
  res[11][0]=a091;
  res[11][1]=a002;
  res[11][2]=a001;
  a090=(-a090);
  res[12][0]=a090;
  a056=(-a056);
  res[12][1]=a056;
  res[13][0]=a103;
  res[13][1]=a095;
  res[13][2]=a038;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_arc_step(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_arc_step_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_arc_step_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_arc_step_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_arc_step_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_arc_step_n_in(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_arc_step_n_out(void) { return 14;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_arc_step_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_arc_step_name_in(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "theta_dot";
    case 2: return "theta_ddot";
    case 3: return "p";
    case 4: return "yd";
    case 5: return "yd_dot";
    case 6: return "yd_ddot";
    case 7: return "yd_dddot";
    case 8: return "beta_p";
    case 9: return "beta_tau";
    case 10: return "q_prev";
    case 11: return "adapt";
    case 12: return "design";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_arc_step_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u_in";
    case 1: return "u_out";
    case 2: return "beta_p_step";
    case 3: return "beta_tau_step";
    case 4: return "q_md";
    case 5: return "q_applied";
    case 6: return "z1";
    case 7: return "z2";
    case 8: return "z3";
    case 9: return "tau_d";
    case 10: return "x3";
    case 11: return "tau_dot_dc";
    case 12: return "tau_ds2";
    case 13: return "q_mds2";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_arc_step_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s5;
    case 5: return casadi_s5;
    case 6: return casadi_s5;
    case 7: return casadi_s5;
    case 8: return casadi_s4;
    case 9: return casadi_s2;
    case 10: return casadi_s0;
    case 11: return casadi_s9;
    case 12: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_arc_step_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s4;
    case 3: return casadi_s2;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s5;
    case 7: return casadi_s5;
    case 8: return casadi_s0;
    case 9: return casadi_s0;
    case 10: return casadi_s0;
    case 11: return casadi_s0;
    case 12: return casadi_s5;
    case 13: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_arc_step_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 13;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_arc_step_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 13*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_pid_law:(theta[3],theta_dot[3],p[3],yd[2],yd_dot[2],integ[2],gains[5])->(u_in[3],u_out[3],integ_next[2],p_target[3],x3[3],q_applied[3]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50;
  a00=PMPM_R(1.);
  a01=PMPM_R(0.);
  a02=arg[2][0];
  a03=PMPM_R(480000.);
  a04=PMPM_R(5.0000000000000017e-02);
  a05=-PMPM_R(5.0000000000000017e-02);
  a06=arg[0][1];
  casadi_real pmpm_sc21; PMPM_SINCOS(a06, pmpm_sc21, a07);
  a08=arg[0][0];
  casadi_real pmpm_sc22; PMPM_SINCOS(a08, a09, pmpm_sc22);
  a10=(a07*a09);
  a11=(a05*a10);
  a12=-PMPM_R(8.6602540378443865e-02);
  a13=pmpm_sc21;
  a14=(a12*a13);
  a11=(a11-a14);
  a04=(a04*a11);
  a14=-PMPM_R(3.3000000000000002e-01);
  a15=arg[0][2];
  casadi_real pmpm_sc23; PMPM_SINCOS(a15, pmpm_sc23, a16);
  a17=pmpm_sc22;
  a18=(a16*a17);
  a09=(a09*a13);
  a15=pmpm_sc23;
  a19=(a09*a15);
  a18=(a18+a19);
  a19=(a05*a18);
  a20=(a07*a15);
  a21=(a12*a20);
  a19=(a19+a21);
  a21=(a14*a19);
  a04=(a04+a21);
  a21=PMPM_R(1.0000000000000003e-01);
  a21=(a21*a19);
  a22=PMPM_R(1.2890000000000001e-01);
  a21=(a21+a22);
  a23=PMPM_R(1.7320508075688773e-01);
  a09=(a09*a16);
  a17=(a17*a15);
  a09=(a09-a17);
  a17=(a05*a09);
  a07=(a07*a16);
  a24=(a12*a07);
  a17=(a17+a24);
  a23=(a23*a17);
  a21=(a21+a23);
  a23=PMPM_R(6.6000000000000003e-01);
  a24=(a23*a11);
  a21=(a21+a24);
  a21=pmpm_sqrt(a21);
  a04=(a04/a21);
  a24=(a04*a07);
  a25=PMPM_R(3.3000000000000002e-01);
  a26=(a25*a17);
  a12=(a12*a11);
  a26=(a26+a12);
  a26=(a26/a21);
  a12=(a26*a20);
  a24=(a24+a12);
  a12=PMPM_R(8.6602540378443865e-02);
  a12=(a12*a19);
  a05=(a05*a17);
  a12=(a12+a05);
  a12=(a12/a21);
  a12=(a12*a13);
  a24=(a24-a12);
  a12=PMPM_R(150.);
  a05=PMPM_R(8.6602540378443837e-02);
  a17=-PMPM_R(5.0000000000000044e-02);
  a19=(a17*a10);
  a11=(a05*a13);
  a19=(a19-a11);
  a11=(a05*a19);
  a27=(a17*a09);
  a28=(a05*a07);
  a27=(a27+a28);
  a28=(a25*a27);
  a11=(a11+a28);
  a28=PMPM_R(1.0000000000000009e-01);
  a29=(a17*a18);
  a05=(a05*a20);
  a29=(a29+a05);
  a28=(a28*a29);
  a28=(a28+a22);
  a05=(a23*a19);
  a28=(a28+a05);
  a05=-PMPM_R(1.7320508075688767e-01);
  a05=(a05*a27);
  a28=(a28+a05);
  a28=pmpm_sqrt(a28);
  a11=(a11/a28);
  a05=(a11*a16);
  a30=PMPM_R(5.0000000000000044e-02);
  a30=(a30*a19);
  a19=(a14*a29);
  a30=(a30+a19);
  a30=(a30/a28);
  a19=(a30*a15);
  a05=(a05-a19);
  a19=(a12*a05);
  a31=(a24*a19);
  a32=-PMPM_R(3.3333333333333331e-01);
  a33=(a32*a05);
  a34=PMPM_R(3.3333333333333331e-01);
  a26=(a26*a16);
  a04=(a04*a15);
  a26=(a26-a04);
  a04=(a34*a26);
  a35=(a33+a04);
  a36=arg[6][3];
  a37=(-a36);
  a38=PMPM_R(5.0000000000000001e-03);
  a39=arg[3][0];
  a40=(a38*a39);
  a41=arg[5][0];
  a40=(a40+a41);
  a42=-PMPM_R(5.0000000000000001e-03);
  a43=(a42*a08);
  a40=(a40+a43);
  a40=casadi_fmax(a37,a40);
  a40=casadi_fmin(a36,a40);
  a43=arg[6][1];
  a44=(a40*a43);
  a39=(a39-a08);
  a08=arg[6][0];
  a45=(a39*a08);
  a44=(a44+a45);
  a45=arg[4][0];
  a46=arg[1][0];
  a45=(a45-a46);
  a46=arg[6][2];
  a45=(a45*a46);
  a44=(a44+a45);
  a45=(a35*a44);
  a31=(a31+a45);
  a30=(a30*a07);
  a11=(a11*a20);
  a30=(a30+a11);
  a11=-PMPM_R(8.6602540378443837e-02);
  a11=(a11*a29);
  a17=(a17*a27);
  a11=(a11+a17);
  a11=(a11/a28);
  a11=(a11*a13);
  a30=(a30-a11);
  a32=(a32*a30);
  a11=(a34*a24);
  a17=(a32+a11);
  a27=arg[3][1];
  a38=(a38*a27);
  a29=arg[5][1];
  a38=(a38+a29);
  a42=(a42*a06);
  a38=(a38+a42);
  a37=casadi_fmax(a37,a38);
  a36=casadi_fmin(a36,a37);
  a43=(a36*a43);
  a27=(a27-a06);
  a08=(a27*a08);
  a43=(a43+a08);
  a08=arg[4][1];
  a06=arg[1][1];
  a08=(a08-a06);
  a08=(a08*a46);
  a43=(a43+a08);
  a08=(a17*a43);
  a31=(a31-a08);
  a08=(a12*a30);
  a46=(a26*a08);
  a31=(a31-a46);
  a46=-PMPM_R(1.0000000000000001e-01);
  a06=PMPM_R(1.0000000000000001e-01);
  a10=(a06*a10);
  a37=PMPM_R(6.1232339957367663e-18);
  a38=(a37*a13);
  a10=(a10-a38);
  a46=(a46*a10);
  a18=(a06*a18);
  a38=(a37*a20);
  a18=(a18+a38);
  a14=(a14*a18);
  a46=(a46+a14);
  a23=(a23*a10);
  a23=(a23+a22);
  a22=-PMPM_R(2.0000000000000001e-01);
  a22=(a22*a18);
  a23=(a23+a22);
  a22=-PMPM_R(1.2246467991473533e-17);
  a09=(a06*a09);
  a14=(a37*a07);
  a09=(a09+a14);
  a22=(a22*a09);
  a23=(a23+a22);
  a23=pmpm_sqrt(a23);
  a46=(a46/a23);
  a07=(a46*a07);
  a37=(a37*a10);
  a25=(a25*a09);
  a37=(a37+a25);
  a37=(a37/a23);
  a20=(a37*a20);
  a07=(a07+a20);
  a06=(a06*a09);
  a09=-PMPM_R(6.1232339957367663e-18);
  a09=(a09*a18);
  a06=(a06+a09);
  a06=(a06/a23);
  a06=(a06*a13);
  a07=(a07-a06);
  a06=(a35*a07);
  a37=(a37*a16);
  a46=(a46*a15);
  a37=(a37-a46);
  a46=(a34*a37);
  a33=(a33+a46);
  a15=(a33*a24);
  a06=(a06-a15);
  a46=(a46-a04);
  a04=(a46*a30);
  a06=(a06+a04);
  a31=(a31/a06);
  a04=PMPM_R(8473.);
  a15=PMPM_R(3.3333333333333335e+00);
  a16=PMPM_R(3.5999999999999999e-01);
  a23=(a16-a23);
  a13=(a15*a23);
  a09=casadi_sq(a13);
  a09=(a04*a09);
  a18=-PMPM_R(2.9500000000000000e+01);
  a09=(a09+a18);
  a20=-PMPM_R(10440.);
  a23=(a20*a23);
  a09=(a09+a23);
  a31=(a31-a09);
  a23=PMPM_R(4.2700000000000004e-03);
  a13=(a00-a13);
  a13=casadi_sq(a13);
  a13=(a23*a13);
  a25=-PMPM_R(1.6999999999999999e-03);
  a13=(a13+a25);
  a31=(a31/a13);
  a31=casadi_fmax(a01,a31);
  a31=casadi_fmin(a03,a31);
  a10=(a02-a31);
  a22=arg[6][4];
  a14=(a10*a22);
  a38=(-a14);
  a38=casadi_fmax(a01,a38);
  a38=casadi_fmin(a00,a38);
  res[0][0]=a38;
  a42=arg[2][1];
  a08=(a37*a08);
  a45=(a33*a44);
  a08=(a08-a45);
  a45=(a34*a07);
  a32=(a32+a45);
  a47=(a32*a43);
  a08=(a08+a47);
  a19=(a07*a19);
  a08=(a08-a19);
  a08=(a08/a06);
  a21=(a16-a21);
  a19=(a15*a21);
  a47=casadi_sq(a19);
  a47=(a04*a47);
  a47=(a47+a18);
  a21=(a20*a21);
  a47=(a47+a21);
  a08=(a08-a47);
  a19=(a00-a19);
  a19=casadi_sq(a19);
  a19=(a23*a19);
  a19=(a19+a25);
  a08=(a08/a19);
  a08=casadi_fmax(a01,a08);
  a08=casadi_fmin(a03,a08);
  a21=(a42-a08);
  a48=(a21*a22);
  a49=(-a48);
  a49=casadi_fmax(a01,a49);
  a49=casadi_fmin(a00,a49);
  res[0][1]=a49;
  a50=arg[2][2];
  a44=(a46*a44);
  a11=(a11-a45);
  a43=(a11*a43);
  a44=(a44+a43);
  a12=(a12*a07);
  a12=(a12*a26);
  a44=(a44+a12);
  a12=-PMPM_R(150.);
  a12=(a12*a37);
  a12=(a12*a24);
  a44=(a44+a12);
  a44=(a44/a06);
  a16=(a16-a28);
  a15=(a15*a16);
  a28=casadi_sq(a15);
  a04=(a04*a28);
  a04=(a04+a18);
  a20=(a20*a16);
  a04=(a04+a20);
  a44=(a44-a04);
  a15=(a00-a15);
  a15=casadi_sq(a15);
  a23=(a23*a15);
  a23=(a23+a25);
  a44=(a44/a23);
  a44=casadi_fmax(a01,a44);
  a44=casadi_fmin(a03,a44);
  a25=(a50-a44);
  a15=(a25*a22);
  a20=(-a15);
  a20=casadi_fmax(a01,a20);
  a20=casadi_fmin(a00,a20);
  res[0][2]=a20;
  a14=casadi_fmax(a01,a14);
  a14=casadi_fmin(a00,a14);
  res[1][0]=a14;
  a48=casadi_fmax(a01,a48);
  a48=casadi_fmin(a00,a48);
  res[1][1]=a48;
  a15=casadi_fmax(a01,a15);
  a15=casadi_fmin(a00,a15);
  res[1][2]=a15;
  a22=(PMPM_R(1.)/a22);
  a16=(a02+a22);
  a16=casadi_fmin(a03,a16);
  a16=(a16<=a31);
  a16=(a16?a00:0);
  a18=(a02-a22);
  a18=casadi_fmax(a01,a18);
  a18=(a31<=a18);
  a18=(a18?a00:0);
  a16=(a16-a18);
  a39=(a39/a06);
  a35=(a39*a35);
  a35=(a16*a35);
  a18=(a42+a22);
  a18=casadi_fmin(a03,a18);
  a18=(a18<=a08);
  a18=(a18?a00:0);
  a28=(a42-a22);
  a28=casadi_fmax(a01,a28);
  a28=(a08<=a28);
  a28=(a28?a00:0);
  a18=(a18-a28);
  a33=(a39*a33);
  a33=(a18*a33);
  a33=(-a33);
  a35=casadi_fmax(a35,a33);
  a33=(a50+a22);
  a03=casadi_fmin(a03,a33);
  a03=(a03<=a44);
  a03=(a03?a00:0);
  a22=(a50-a22);
  a22=casadi_fmax(a01,a22);
  a22=(a44<=a22);
  a22=(a22?a00:0);
  a03=(a03-a22);
  a39=(a39*a46);
  a39=(a03*a39);
  a35=casadi_fmax(a35,a39);
  a35=(a01<a35);
  a41=(a35?a41:0);
  a35=(!a35);
  a35=(a35?a40:0);
  a41=(a41+a35);
  res[2][0]=a41;
  a27=(a27/a06);
  a17=(a27*a17);
  a16=(a16*a17);
  a16=(-a16);
  a32=(a27*a32);
  a18=(a18*a32);
  a16=casadi_fmax(a16,a18);
  a27=(a27*a11);
  a03=(a03*a27);
  a16=casadi_fmax(a16,a03);
  a16=(a01<a16);
  a29=(a16?a29:0);
  a16=(!a16);
  a16=(a16?a36:0);
  a29=(a29+a16);
  res[2][1]=a29;
  res[3][0]=a31;
  res[3][1]=a08;
  res[3][2]=a44;
  a13=(a13*a02);
  a44=(a09+a13);
  a07=(a07*a44);
  a19=(a19*a42);
  a08=(a47+a19);
  a24=(a24*a08);
  a07=(a07+a24);
  a23=(a23*a50);
  a24=(a04+a23);
  a30=(a30*a24);
  a07=(a07+a30);
  res[4][0]=a07;
  a37=(a37*a44);
  a26=(a26*a08);
  a37=(a37+a26);
  a05=(a05*a24);
  a37=(a37+a05);
  res[4][1]=a37;
  a09=(a34*a09);
  a47=(a34*a47);
  a09=(a09+a47);
  a04=(a34*a04);
  a09=(a09+a04);
  a13=(a34*a13);
  a09=(a09+a13);
  a19=(a34*a19);
  a09=(a09+a19);
  a34=(a34*a23);
  a09=(a09+a34);
  res[4][2]=a09;
  a09=PMPM_R(4.1169409423049810e-06);
  a34=PMPM_R(1.7521702631525972e-07);
  a23=PMPM_R(5.2828178771717416e-01);
  a10=(a10<a01);
  a19=PMPM_R(101325.);
  a02=(a19+a02);
  a13=(a10?a02:0);
  a04=(!a10);
  a47=(a04?a19:0);
  a13=(a13+a47);
  a47=PMPM_R(581325.);
  a10=(a10?a47:0);
  a04=(a04?a02:0);
  a10=(a10+a04);
  a13=(a13/a10);
  a13=casadi_fmax(a23,a13);
  a13=casadi_fmin(a00,a13);
  a04=PMPM_R(7.1428571428571430e-01);
  a02=pmpm_pow(a13,a04);
  a13=(a13/a02);
  a13=(a00-a13);
  a13=pmpm_sqrt(a13);
  a37=PMPM_R(1.5617376188860607e-01);
  a02=(a37*a02);
  a13=(a13*a02);
  a13=(a34*a13);
  a13=(a13*a10);
  a13=casadi_fmax(a09,a13);
  a38=(a38-a14);
  a13=(a13*a38);
  res[5][0]=a13;
  a21=(a21<a01);
  a42=(a19+a42);
  a13=(a21?a42:0);
  a38=(!a21);
  a14=(a38?a19:0);
  a13=(a13+a14);
  a21=(a21?a47:0);
  a38=(a38?a42:0);
  a21=(a21+a38);
  a13=(a13/a21);
  a13=casadi_fmax(a23,a13);
  a13=casadi_fmin(a00,a13);
  a38=pmpm_pow(a13,a04);
  a13=(a13/a38);
  a13=(a00-a13);
  a13=pmpm_sqrt(a13);
  a38=(a37*a38);
  a13=(a13*a38);
  a13=(a34*a13);
  a13=(a13*a21);
  a13=casadi_fmax(a09,a13);
  a49=(a49-a48);
  a13=(a13*a49);
  res[5][1]=a13;
  a25=(a25<a01);
  a50=(a19+a50);
  a01=(a25?a50:0);
  a13=(!a25);
  a19=(a13?a19:0);
  a01=(a01+a19);
  a25=(a25?a47:0);
  a13=(a13?a50:0);
  a25=(a25+a13);
  a01=(a01/a25);
  a23=casadi_fmax(a23,a01);
  a23=casadi_fmin(a00,a23);
  a04=pmpm_pow(a23,a04);
  a23=(a23/a04);
  a00=(a00-a23);
  a00=pmpm_sqrt(a00);
  a37=(a37*a04);
  a00=(a00*a37);
  a34=(a34*a00);
  a34=(a34*a25);
  a09=casadi_fmax(a09,a34);
  a20=(a20-a15);
  a09=(a09*a20);
  res[5][2]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_pid_law(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_pid_law_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_pid_law_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_pid_law_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_pid_law_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_pid_law_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_pid_law_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_pid_law_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_pid_law_name_in(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "theta_dot";
    case 2: return "p";
    case 3: return "yd";
    case 4: return "yd_dot";
    case 5: return "integ";
    case 6: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_pid_law_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u_in";
    case 1: return "u_out";
    case 2: return "integ_next";
    case 3: return "p_target";
    case 4: return "x3";
    case 5: return "q_applied";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_pid_law_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s5;
    case 4: return casadi_s5;
    case 5: return casadi_s5;
    case 6: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_pid_law_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s5;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_pid_law_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_pid_law_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pmpm_plant_rhs:(x[19],cmd[6],d_p[3],params[23])->(x_dot[19]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86;
  a00=arg[0][3];
  res[0][0]=a00;
  a01=arg[0][4];
  res[0][1]=a01;
  a02=arg[0][5];
  res[0][2]=a02;
  a03=PMPM_R(8473.);
  a04=PMPM_R(3.3333333333333335e+00);
  a05=PMPM_R(3.5999999999999999e-01);
  a06=PMPM_R(6.6000000000000003e-01);
  a07=PMPM_R(1.0000000000000001e-01);
  a08=arg[0][1];
  casadi_real pmpm_sc24; PMPM_SINCOS(a08, pmpm_sc24, a09);
  a10=arg[0][0];
  casadi_real pmpm_sc25; PMPM_SINCOS(a10, a11, pmpm_sc25);
  a12=(a09*a11);
  a13=(a07*a12);
  a14=PMPM_R(6.1232339957367663e-18);
  a08=pmpm_sc24;
  a15=(a14*a08);
  a13=(a13-a15);
  a15=(a06*a13);
  a16=PMPM_R(1.2890000000000001e-01);
  a15=(a15+a16);
  a17=-PMPM_R(2.0000000000000001e-01);
  a18=arg[0][2];
  casadi_real pmpm_sc26; PMPM_SINCOS(a18, pmpm_sc26, a19);
  a10=pmpm_sc25;
  a20=(a19*a10);
  a21=(a11*a08);
  a18=pmpm_sc26;
  a22=(a21*a18);
  a20=(a20+a22);
  a22=(a07*a20);
  a23=(a09*a18);
  a24=(a14*a23);
  a22=(a22+a24);
  a17=(a17*a22);
  a15=(a15+a17);
  a17=-PMPM_R(1.2246467991473533e-17);
  a24=(a21*a19);
  a25=(a10*a18);
  a24=(a24-a25);
  a25=(a07*a24);
  a26=(a09*a19);
  a27=(a14*a26);
  a25=(a25+a27);
  a17=(a17*a25);
  a15=(a15+a17);
  a17=pmpm_sqrt(a15);
  a27=(a05-a17);
  a28=(a04*a27);
  a29=casadi_sq(a28);
  a29=(a03*a29);
  a30=-PMPM_R(2.9500000000000000e+01);
  a29=(a29+a30);
  a31=-PMPM_R(10440.);
  a27=(a31*a27);
  a29=(a29+a27);
  a27=arg[3][9];
  a29=(a29*a27);
  a32=arg[3][19];
  a33=arg[0][15];
  a34=(a32*a33);
  a29=(a29-a34);
  a34=-PMPM_R(1.0000000000000001e-01);
  a35=(a34*a13);
  a36=-PMPM_R(3.3000000000000002e-01);
  a37=(a36*a22);
  a35=(a35+a37);
  a37=(a35/a17);
  a38=(a37*a26);
  a39=(a14*a13);
  a40=PMPM_R(3.3000000000000002e-01);
  a41=(a40*a25);
  a39=(a39+a41);
  a41=(a39/a17);
  a42=(a41*a23);
  a38=(a38+a42);
  a42=(a07*a25);
  a43=-PMPM_R(6.1232339957367663e-18);
  a44=(a43*a22);
  a42=(a42+a44);
  a44=(a42/a17);
  a45=(a44*a08);
  a38=(a38-a45);
  a45=(a38*a00);
  a46=(a44*a02);
  a45=(a45+a46);
  a46=(a41*a19);
  a47=(a37*a18);
  a46=(a46-a47);
  a47=(a46*a01);
  a45=(a45+a47);
  a47=arg[3][6];
  a48=(a45/a47);
  a48=pmpm_tanh(a48);
  a49=arg[3][5];
  a48=(a48*a49);
  a29=(a29-a48);
  a48=arg[3][7];
  a50=(a45*a48);
  a29=(a29-a50);
  a50=PMPM_R(4.2700000000000004e-03);
  a51=PMPM_R(1.);
  a28=(a51-a28);
  a52=casadi_sq(a28);
  a53=(a50*a52);
  a54=-PMPM_R(1.6999999999999999e-03);
  a53=(a53+a54);
  a55=arg[3][8];
  a53=(a53*a55);
  a56=arg[0][6];
  a53=(a53*a56);
  a29=(a29+a53);
  a53=(a08*a00);
  a53=(a02-a53);
  a57=(a25*a53);
  a58=(a26*a00);
  a59=(a18*a01);
  a58=(a58-a59);
  a59=(a13*a58);
  a57=(a57-a59);
  a59=(a57/a17);
  a60=(a36*a59);
  a61=(a22*a58);
  a62=(a23*a00);
  a63=(a19*a01);
  a62=(a62+a63);
  a25=(a25*a62);
  a61=(a61-a25);
  a25=(a40*a61);
  a25=(a25/a17);
  a34=(a34*a57);
  a34=(a34/a17);
  a25=(a25+a34);
  a13=(a13*a62);
  a22=(a22*a53);
  a13=(a13-a22);
  a22=(a43*a13);
  a22=(a22/a17);
  a25=(a25+a22);
  a25=(a25/a15);
  a35=(a25*a35);
  a60=(a60-a35);
  a35=(a07/a17);
  a15=(a61*a35);
  a60=(a60-a15);
  a15=(a60*a26);
  a14=(a14*a61);
  a14=(a14/a17);
  a39=(a25*a39);
  a14=(a14-a39);
  a39=(a40*a13);
  a39=(a39/a17);
  a14=(a14+a39);
  a39=(a14*a23);
  a15=(a15+a39);
  a43=(a43*a59);
  a13=(a13*a35);
  a43=(a43+a13);
  a25=(a25*a42);
  a43=(a43-a25);
  a25=(a43*a08);
  a15=(a15-a25);
  a25=(a08*a01);
  a42=(a25*a19);
  a13=(a23*a02);
  a42=(a42+a13);
  a13=(a37*a42);
  a15=(a15-a13);
  a13=(a26*a02);
  a35=(a25*a18);
  a13=(a13-a35);
  a35=(a41*a13);
  a15=(a15+a35);
  a35=(a09*a01);
  a59=(a44*a35);
  a15=(a15-a59);
  a15=(a15*a00);
  a43=(a43*a02);
  a15=(a15+a43);
  a14=(a14*a19);
  a60=(a60*a18);
  a14=(a14-a60);
  a60=(a19*a02);
  a37=(a37*a60);
  a14=(a14-a37);
  a37=(a18*a02);
  a41=(a41*a37);
  a14=(a14-a41);
  a14=(a14*a01);
  a15=(a15+a14);
  a14=arg[3][17];
  a07=(a07*a14);
  a15=(a15*a07);
  a29=(a29-a15);
  a15=(a29*a38);
  a09=(a09*a10);
  a14=(a09*a02);
  a41=(a11*a01);
  a14=(a14-a41);
  a41=PMPM_R(2.0000000000000000e-02);
  a43=arg[3][0];
  a41=(a41*a43);
  a59=(a14*a41);
  a39=(a10*a01);
  a17=(a12*a02);
  a39=(a39+a17);
  a17=(a59*a39);
  a61=(a35*a02);
  a22=PMPM_R(2.9999999999999999e-02);
  a22=(a22*a43);
  a61=(a61*a22);
  a17=(a17-a61);
  a61=(a39*a22);
  a43=(a61*a14);
  a17=(a17-a43);
  a43=arg[2][0];
  a43=(a17+a43);
  a15=(a15-a43);
  a43=PMPM_R(1.0000000000000003e-01);
  a34=-PMPM_R(5.0000000000000017e-02);
  a57=(a34*a20);
  a63=-PMPM_R(8.6602540378443865e-02);
  a64=(a63*a23);
  a57=(a57+a64);
  a43=(a43*a57);
  a43=(a43+a16);
  a64=PMPM_R(1.7320508075688773e-01);
  a65=(a34*a24);
  a66=(a63*a26);
  a65=(a65+a66);
  a64=(a64*a65);
  a43=(a43+a64);
  a64=(a34*a12);
  a66=(a63*a08);
  a64=(a64-a66);
  a66=(a06*a64);
  a43=(a43+a66);
  a66=pmpm_sqrt(a43);
  a67=(a05-a66);
  a68=(a04*a67);
  a69=casadi_sq(a68);
  a69=(a03*a69);
  a69=(a69+a30);
  a67=(a31*a67);
  a69=(a69+a67);
  a69=(a69*a27);
  a67=arg[0][16];
  a70=(a32*a67);
  a69=(a69-a70);
  a70=PMPM_R(5.0000000000000017e-02);
  a71=(a70*a64);
  a72=(a36*a57);
  a71=(a71+a72);
  a72=(a71/a66);
  a73=(a72*a26);
  a74=(a40*a65);
  a75=(a63*a64);
  a74=(a74+a75);
  a75=(a74/a66);
  a76=(a75*a23);
  a73=(a73+a76);
  a76=PMPM_R(8.6602540378443865e-02);
  a77=(a76*a57);
  a34=(a34*a65);
  a77=(a77+a34);
  a34=(a77/a66);
  a78=(a34*a08);
  a73=(a73-a78);
  a78=(a73*a00);
  a79=(a34*a02);
  a78=(a78+a79);
  a79=(a75*a19);
  a80=(a72*a18);
  a79=(a79-a80);
  a80=(a79*a01);
  a78=(a78+a80);
  a80=(a78/a47);
  a80=pmpm_tanh(a80);
  a80=(a80*a49);
  a69=(a69-a80);
  a80=(a78*a48);
  a69=(a69-a80);
  a68=(a51-a68);
  a80=casadi_sq(a68);
  a81=(a50*a80);
  a81=(a81+a54);
  a81=(a81*a55);
  a82=arg[0][7];
  a81=(a81*a82);
  a69=(a69+a81);
  a81=(a65*a53);
  a83=(a64*a58);
  a81=(a81-a83);
  a83=(a81/a66);
  a84=(a36*a83);
  a85=(a57*a58);
  a65=(a65*a62);
  a85=(a85-a65);
  a65=(a70/a66);
  a86=(a85*a65);
  a84=(a84+a86);
  a70=(a70*a81);
  a70=(a70/a66);
  a64=(a64*a62);
  a57=(a57*a53);
  a64=(a64-a57);
  a57=(a76*a64);
  a57=(a57/a66);
  a70=(a70+a57);
  a57=(a40*a85);
  a57=(a57/a66);
  a70=(a70+a57);
  a70=(a70/a43);
  a71=(a70*a71);
  a84=(a84-a71);
  a71=(a84*a26);
  a43=(a40*a64);
  a43=(a43/a66);
  a74=(a70*a74);
  a43=(a43-a74);
  a63=(a63*a85);
  a63=(a63/a66);
  a43=(a43+a63);
  a63=(a43*a23);
  a71=(a71+a63);
  a76=(a76*a83);
  a70=(a70*a77);
  a76=(a76-a70);
  a64=(a64*a65);
  a76=(a76-a64);
  a64=(a76*a08);
  a71=(a71-a64);
  a64=(a72*a42);
  a71=(a71-a64);
  a64=(a75*a13);
  a71=(a71+a64);
  a64=(a34*a35);
  a71=(a71-a64);
  a71=(a71*a00);
  a76=(a76*a02);
  a71=(a71+a76);
  a43=(a43*a19);
  a84=(a84*a18);
  a43=(a43-a84);
  a72=(a72*a60);
  a43=(a43-a72);
  a75=(a75*a37);
  a43=(a43-a75);
  a43=(a43*a01);
  a71=(a71+a43);
  a71=(a71*a07);
  a69=(a69-a71);
  a71=(a69*a73);
  a15=(a15+a71);
  a71=PMPM_R(1.0000000000000009e-01);
  a43=-PMPM_R(5.0000000000000044e-02);
  a20=(a43*a20);
  a75=PMPM_R(8.6602540378443837e-02);
  a72=(a75*a23);
  a20=(a20+a72);
  a71=(a71*a20);
  a71=(a71+a16);
  a16=(a43*a12);
  a72=(a75*a08);
  a16=(a16-a72);
  a06=(a06*a16);
  a71=(a71+a06);
  a06=-PMPM_R(1.7320508075688767e-01);
  a24=(a43*a24);
  a72=(a75*a26);
  a24=(a24+a72);
  a06=(a06*a24);
  a71=(a71+a06);
  a06=pmpm_sqrt(a71);
  a05=(a05-a06);
  a04=(a04*a05);
  a72=casadi_sq(a04);
  a03=(a03*a72);
  a03=(a03+a30);
  a31=(a31*a05);
  a03=(a03+a31);
  a03=(a03*a27);
  a27=arg[0][17];
  a32=(a32*a27);
  a03=(a03-a32);
  a32=PMPM_R(5.0000000000000044e-02);
  a31=(a32*a16);
  a05=(a36*a20);
  a31=(a31+a05);
  a05=(a31/a06);
  a30=(a05*a26);
  a72=(a75*a16);
  a84=(a40*a24);
  a72=(a72+a84);
  a84=(a72/a06);
  a76=(a84*a23);
  a30=(a30+a76);
  a76=-PMPM_R(8.6602540378443837e-02);
  a64=(a76*a20);
  a43=(a43*a24);
  a64=(a64+a43);
  a43=(a64/a06);
  a65=(a43*a08);
  a30=(a30-a65);
  a65=(a30*a00);
  a70=(a43*a02);
  a65=(a65+a70);
  a70=(a84*a19);
  a77=(a05*a18);
  a70=(a70-a77);
  a77=(a70*a01);
  a65=(a65+a77);
  a47=(a65/a47);
  a47=pmpm_tanh(a47);
  a47=(a47*a49);
  a03=(a03-a47);
  a48=(a65*a48);
  a03=(a03-a48);
  a04=(a51-a04);
  a48=casadi_sq(a04);
  a50=(a50*a48);
  a50=(a50+a54);
  a50=(a50*a55);
  a55=arg[0][8];
  a50=(a50*a55);
  a03=(a03+a50);
  a50=(a24*a53);
  a54=(a16*a58);
  a50=(a50-a54);
  a54=(a50/a06);
  a36=(a36*a54);
  a47=(a20*a58);
  a24=(a24*a62);
  a47=(a47-a24);
  a24=(a32/a06);
  a49=(a47*a24);
  a36=(a36+a49);
  a32=(a32*a50);
  a32=(a32/a06);
  a50=(a40*a47);
  a50=(a50/a06);
  a32=(a32+a50);
  a16=(a16*a62);
  a20=(a20*a53);
  a16=(a16-a20);
  a20=(a76*a16);
  a20=(a20/a06);
  a32=(a32+a20);
  a32=(a32/a71);
  a31=(a32*a31);
  a36=(a36-a31);
  a31=(a36*a26);
  a75=(a75*a47);
  a75=(a75/a06);
  a72=(a32*a72);
  a75=(a75-a72);
  a40=(a40*a16);
  a40=(a40/a06);
  a75=(a75+a40);
  a40=(a75*a23);
  a31=(a31+a40);
  a76=(a76*a54);
  a32=(a32*a64);
  a76=(a76-a32);
  a16=(a16*a24);
  a76=(a76-a16);
  a16=(a76*a08);
  a31=(a31-a16);
  a42=(a05*a42);
  a31=(a31-a42);
  a13=(a84*a13);
  a31=(a31+a13);
  a35=(a43*a35);
  a31=(a31-a35);
  a31=(a31*a00);
  a76=(a76*a02);
  a31=(a31+a76);
  a75=(a75*a19);
  a36=(a36*a18);
  a75=(a75-a36);
  a05=(a05*a60);
  a75=(a75-a05);
  a84=(a84*a37);
  a75=(a75-a84);
  a75=(a75*a01);
  a31=(a31+a75);
  a31=(a31*a07);
  a03=(a03-a31);
  a31=(a03*a30);
  a15=(a15+a31);
  a31=arg[3][1];
  a58=(a58*a31);
  a26=(a58*a26);
  a15=(a15-a26);
  a26=arg[3][2];
  a62=(a62*a26);
  a23=(a62*a23);
  a15=(a15-a23);
  a23=arg[3][3];
  a53=(a53*a23);
  a23=(a53*a08);
  a15=(a15+a23);
  a23=arg[3][4];
  a26=(a12*a23);
  a15=(a15+a26);
  a26=casadi_sq(a46);
  a26=(a26*a07);
  a31=casadi_sq(a10);
  a31=(a22*a31);
  a26=(a26+a31);
  a31=casadi_sq(a79);
  a31=(a31*a07);
  a26=(a26+a31);
  a31=casadi_sq(a70);
  a31=(a31*a07);
  a26=(a26+a31);
  a31=casadi_sq(a11);
  a31=(a41*a31);
  a26=(a26+a31);
  a31=casadi_sq(a44);
  a31=(a31*a07);
  a75=casadi_sq(a12);
  a75=(a22*a75);
  a84=casadi_sq(a08);
  a84=(a22*a84);
  a75=(a75+a84);
  a31=(a31+a75);
  a75=casadi_sq(a34);
  a75=(a75*a07);
  a31=(a31+a75);
  a75=casadi_sq(a43);
  a75=(a75*a07);
  a31=(a31+a75);
  a75=casadi_sq(a09);
  a75=(a41*a75);
  a31=(a31+a75);
  a75=(a26*a31);
  a84=(a46*a44);
  a84=(a84*a07);
  a37=(a12*a10);
  a37=(a37*a22);
  a05=(a09*a11);
  a05=(a05*a41);
  a37=(a37-a05);
  a84=(a84+a37);
  a37=(a79*a34);
  a37=(a37*a07);
  a84=(a84+a37);
  a37=(a70*a43);
  a37=(a37*a07);
  a84=(a84+a37);
  a37=casadi_sq(a84);
  a75=(a75-a37);
  a37=(a15*a75);
  a05=(a29*a46);
  a60=arg[2][1];
  a05=(a05-a60);
  a60=(a69*a79);
  a05=(a05+a60);
  a60=(a03*a70);
  a05=(a05+a60);
  a58=(a58*a18);
  a05=(a05+a58);
  a62=(a62*a19);
  a05=(a05-a62);
  a62=(a08*a02);
  a62=(a00-a62);
  a19=(a22*a62);
  a14=(a19*a14);
  a58=(a09*a00);
  a21=(a21*a01);
  a58=(a58-a21);
  a58=(a58*a02);
  a21=(a11*a00);
  a21=(a21*a01);
  a58=(a58-a21);
  a58=(a58*a22);
  a14=(a14+a58);
  a59=(a59*a62);
  a14=(a14-a59);
  a59=(a14*a10);
  a05=(a05-a59);
  a61=(a61*a62);
  a62=(a12*a00);
  a25=(a25*a10);
  a62=(a62+a25);
  a62=(a62*a02);
  a00=(a10*a00);
  a00=(a00*a01);
  a62=(a62+a00);
  a62=(a62*a41);
  a61=(a61-a62);
  a19=(a19*a39);
  a61=(a61-a19);
  a11=(a61*a11);
  a05=(a05+a11);
  a10=(a10*a08);
  a10=(a10*a23);
  a05=(a05+a10);
  a10=(a38*a07);
  a23=(a10*a44);
  a11=(a22*a08);
  a23=(a23-a11);
  a11=(a73*a07);
  a19=(a11*a34);
  a23=(a23+a19);
  a19=(a30*a07);
  a39=(a19*a43);
  a23=(a23+a39);
  a39=(a23*a84);
  a46=(a46*a10);
  a79=(a79*a11);
  a46=(a46+a79);
  a70=(a70*a19);
  a46=(a46+a70);
  a70=(a46*a31);
  a39=(a39-a70);
  a70=(a05*a39);
  a37=(a37+a70);
  a29=(a29*a44);
  a44=arg[2][2];
  a53=(a53+a44);
  a29=(a29-a53);
  a69=(a69*a34);
  a29=(a29+a69);
  a03=(a03*a43);
  a29=(a29+a03);
  a17=(a17*a08);
  a29=(a29+a17);
  a14=(a14*a12);
  a29=(a29-a14);
  a61=(a61*a09);
  a29=(a29-a61);
  a61=(a46*a84);
  a09=(a23*a26);
  a61=(a61-a09);
  a09=(a29*a61);
  a37=(a37+a09);
  a09=(a39*a46);
  a38=casadi_sq(a38);
  a38=(a38*a07);
  a38=(a38+a22);
  a73=casadi_sq(a73);
  a73=(a73*a07);
  a38=(a38+a73);
  a30=casadi_sq(a30);
  a30=(a30*a07);
  a38=(a38+a30);
  a75=(a75*a38);
  a09=(a09+a75);
  a75=(a61*a23);
  a09=(a09+a75);
  a37=(a37/a09);
  res[0][3]=a37;
  a39=(a15*a39);
  a37=(a46*a23);
  a84=(a38*a84);
  a37=(a37-a84);
  a84=(a29*a37);
  a39=(a39+a84);
  a31=(a38*a31);
  a23=casadi_sq(a23);
  a31=(a31-a23);
  a31=(a05*a31);
  a39=(a39+a31);
  a39=(a39/a09);
  res[0][4]=a39;
  a15=(a15*a61);
  a38=(a38*a26);
  a46=casadi_sq(a46);
  a38=(a38-a46);
  a29=(a29*a38);
  a15=(a15+a29);
  a05=(a05*a37);
  a15=(a15+a05);
  a15=(a15/a09);
  res[0][5]=a15;
  a15=PMPM_R(5.2828178771717416e-01);
  a09=PMPM_R(101325.);
  a56=(a09+a56);
  a05=PMPM_R(581325.);
  a37=arg[0][18];
  a05=(a05-a37);
  a29=casadi_fmin(a56,a05);
  a38=casadi_fmax(a56,a05);
  a29=(a29/a38);
  a29=casadi_fmax(a15,a29);
  a29=casadi_fmin(a51,a29);
  a46=PMPM_R(7.1428571428571430e-01);
  a26=pmpm_pow(a29,a46);
  a29=(a29/a26);
  a29=(a51-a29);
  a29=pmpm_sqrt(a29);
  a61=PMPM_R(1.5617376188860607e-01);
  a26=(a61*a26);
  a29=(a29*a26);
  a29=(a29*a38);
  a38=(a56<=a05);
  a26=(a38?a51:0);
  a38=(!a38);
  a39=-PMPM_R(1.);
  a38=(a38?a39:0);
  a26=(a26+a38);
  a29=(a29*a26);
  a26=PMPM_R(3.0000000000000001e-06);
  a38=arg[3][14];
  a26=(a26*a38);
  a38=arg[3][16];
  a31=pmpm_sqrt(a38);
  a26=(a26/a31);
  a29=(a29*a26);
  a31=arg[0][9];
  a29=(a29*a31);
  a23=arg[3][10];
  a84=(a29*a23);
  a75=casadi_fmin(a09,a56);
  a30=casadi_fmax(a09,a56);
  a75=(a75/a30);
  a75=casadi_fmax(a15,a75);
  a75=casadi_fmin(a51,a75);
  a07=pmpm_pow(a75,a46);
  a75=(a75/a07);
  a75=(a51-a75);
  a75=pmpm_sqrt(a75);
  a07=(a61*a07);
  a75=(a75*a07);
  a75=(a75*a30);
  a30=(a09<=a56);
  a07=(a30?a51:0);
  a30=(!a30);
  a30=(a30?a39:0);
  a07=(a07+a30);
  a75=(a75*a07);
  a75=(a75*a26);
  a07=arg[0][12];
  a75=(a75*a07);
  a30=arg[3][11];
  a75=(a75*a30);
  a84=(a84-a75);
  a75=PMPM_R(287.);
  a75=(a75*a38);
  a84=(a84*a75);
  a38=PMPM_R(4.9377420114420289e-03);
  a73=(a38*a52);
  a22=-PMPM_R(1.9600732691729887e-03);
  a73=(a73+a22);
  a73=(a45*a73);
  a73=(a73*a56);
  a56=arg[3][12];
  a73=(a73*a56);
  a84=(a84-a73);
  a73=PMPM_R(5.8802198075189657e-04);
  a28=(a73*a28);
  a14=-PMPM_R(8.3972065213075830e-01);
  a52=(a14*a52);
  a52=(a52+a51);
  a28=(a28*a52);
  a52=arg[3][13];
  a28=(a28+a52);
  a84=(a84/a28);
  res[0][6]=a84;
  a82=(a09+a82);
  a84=casadi_fmin(a82,a05);
  a28=casadi_fmax(a82,a05);
  a84=(a84/a28);
  a84=casadi_fmax(a15,a84);
  a84=casadi_fmin(a51,a84);
  a12=pmpm_pow(a84,a46);
  a84=(a84/a12);
  a84=(a51-a84);
  a84=pmpm_sqrt(a84);
  a12=(a61*a12);
  a84=(a84*a12);
  a84=(a84*a28);
  a28=(a82<=a05);
  a12=(a28?a51:0);
  a28=(!a28);
  a28=(a28?a39:0);
  a12=(a12+a28);
  a84=(a84*a12);
  a84=(a84*a26);
  a12=arg[0][10];
  a84=(a84*a12);
  a28=(a84*a23);
  a17=casadi_fmin(a09,a82);
  a08=casadi_fmax(a09,a82);
  a17=(a17/a08);
  a17=casadi_fmax(a15,a17);
  a17=casadi_fmin(a51,a17);
  a03=pmpm_pow(a17,a46);
  a17=(a17/a03);
  a17=(a51-a17);
  a17=pmpm_sqrt(a17);
  a03=(a61*a03);
  a17=(a17*a03);
  a17=(a17*a08);
  a08=(a09<=a82);
  a03=(a08?a51:0);
  a08=(!a08);
  a08=(a08?a39:0);
  a03=(a03+a08);
  a17=(a17*a03);
  a17=(a17*a26);
  a03=arg[0][13];
  a17=(a17*a03);
  a17=(a17*a30);
  a28=(a28-a17);
  a28=(a28*a75);
  a17=(a38*a80);
  a17=(a17+a22);
  a17=(a78*a17);
  a17=(a17*a82);
  a17=(a17*a56);
  a28=(a28-a17);
  a68=(a73*a68);
  a80=(a14*a80);
  a80=(a80+a51);
  a68=(a68*a80);
  a68=(a68+a52);
  a28=(a28/a68);
  res[0][7]=a28;
  a55=(a09+a55);
  a28=casadi_fmin(a55,a05);
  a68=casadi_fmax(a55,a05);
  a28=(a28/a68);
  a28=casadi_fmax(a15,a28);
  a28=casadi_fmin(a51,a28);
  a80=pmpm_pow(a28,a46);
  a28=(a28/a80);
  a28=(a51-a28);
  a28=pmpm_sqrt(a28);
  a80=(a61*a80);
  a28=(a28*a80);
  a28=(a28*a68);
  a05=(a55<=a05);
  a68=(a05?a51:0);
  a05=(!a05);
  a05=(a05?a39:0);
  a68=(a68+a05);
  a28=(a28*a68);
  a28=(a28*a26);
  a68=arg[0][11];
  a28=(a28*a68);
  a23=(a28*a23);
  a05=casadi_fmin(a09,a55);
  a80=casadi_fmax(a09,a55);
  a05=(a05/a80);
  a15=casadi_fmax(a15,a05);
  a15=casadi_fmin(a51,a15);
  a46=pmpm_pow(a15,a46);
  a15=(a15/a46);
  a15=(a51-a15);
  a15=pmpm_sqrt(a15);
  a61=(a61*a46);
  a15=(a15*a61);
  a15=(a15*a80);
  a09=(a09<=a55);
  a80=(a09?a51:0);
  a09=(!a09);
  a09=(a09?a39:0);
  a80=(a80+a09);
  a15=(a15*a80);
  a15=(a15*a26);
  a26=arg[0][14];
  a15=(a15*a26);
  a15=(a15*a30);
  a23=(a23-a15);
  a23=(a23*a75);
  a38=(a38*a48);
  a38=(a38+a22);
  a38=(a65*a38);
  a38=(a38*a55);
  a38=(a38*a56);
  a23=(a23-a38);
  a73=(a73*a04);
  a14=(a14*a48);
  a14=(a14+a51);
  a73=(a73*a14);
  a73=(a73+a52);
  a23=(a23/a73);
  res[0][8]=a23;
  a23=arg[1][0];
  a23=(a23-a31);
  a31=arg[3][15];
  a23=(a23/a31);
  res[0][9]=a23;
  a23=arg[1][1];
  a23=(a23-a12);
  a23=(a23/a31);
  res[0][10]=a23;
  a23=arg[1][2];
  a23=(a23-a68);
  a23=(a23/a31);
  res[0][11]=a23;
  a23=arg[1][3];
  a23=(a23-a07);
  a23=(a23/a31);
  res[0][12]=a23;
  a23=arg[1][4];
  a23=(a23-a03);
  a23=(a23/a31);
  res[0][13]=a23;
  a23=arg[1][5];
  a23=(a23-a26);
  a23=(a23/a31);
  res[0][14]=a23;
  a23=casadi_fabs(a45);
  a23=(a23*a33);
  a45=(a45-a23);
  a23=arg[3][20];
  a45=(a45/a23);
  res[0][15]=a45;
  a45=casadi_fabs(a78);
  a45=(a45*a67);
  a78=(a78-a45);
  a78=(a78/a23);
  res[0][16]=a78;
  a78=casadi_fabs(a65);
  a78=(a78*a27);
  a65=(a65-a78);
  a65=(a65/a23);
  res[0][17]=a65;
  a29=(a29+a84);
  a29=(a29+a28);
  a28=arg[3][21];
  a29=(a29*a28);
  a29=(a29-a37);
  a37=arg[3][22];
  a29=(a29/a37);
  res[0][18]=a29;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_plant_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pmpm_plant_rhs_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pmpm_plant_rhs_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pmpm_plant_rhs_incref(void) {
}

CASADI_SYMBOL_EXPORT void pmpm_plant_rhs_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pmpm_plant_rhs_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int pmpm_plant_rhs_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real pmpm_plant_rhs_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_plant_rhs_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "cmd";
    case 2: return "d_p";
    case 3: return "params";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pmpm_plant_rhs_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_plant_rhs_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s10;
    case 1: return casadi_s11;
    case 2: return casadi_s0;
    case 3: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pmpm_plant_rhs_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s10;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pmpm_plant_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pmpm_plant_rhs_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


