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
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31;
  a00=PMPM_R(3.5999999999999999e-01);
  a01=PMPM_R(1.0000000000000001e-01);
  a02=arg[0][1];
  a03=pmpm_cos(a02);
  a04=arg[0][0];
  a05=pmpm_sin(a04);
  a06=(a03*a05);
  a07=(a01*a06);
  a08=PMPM_R(6.1232339957367663e-18);
  a02=pmpm_sin(a02);
  a09=(a08*a02);
  a07=(a07-a09);
  a09=PMPM_R(3.3000000000000002e-01);
  a10=(a07+a09);
  a10=casadi_sq(a10);
  a11=arg[0][2];
  a12=pmpm_cos(a11);
  a04=pmpm_cos(a04);
  a13=(a12*a04);
  a05=(a05*a02);
  a11=pmpm_sin(a11);
  a14=(a05*a11);
  a13=(a13+a14);
  a14=(a01*a13);
  a15=(a03*a11);
  a16=(a08*a15);
  a14=(a14+a16);
  a16=-PMPM_R(1.0000000000000001e-01);
  a17=(a14+a16);
  a17=casadi_sq(a17);
  a10=(a10+a17);
  a05=(a05*a12);
  a04=(a04*a11);
  a05=(a05-a04);
  a04=(a01*a05);
  a03=(a03*a12);
  a17=(a08*a03);
  a04=(a04+a17);
  a17=-PMPM_R(6.1232339957367663e-18);
  a18=(a04+a17);
  a18=casadi_sq(a18);
  a10=(a10+a18);
  a10=pmpm_sqrt(a10);
  a18=(a00-a10);
  res[0][0]=a18;
  a18=-PMPM_R(5.0000000000000017e-02);
  a19=(a18*a13);
  a20=-PMPM_R(8.6602540378443865e-02);
  a21=(a20*a15);
  a19=(a19+a21);
  a21=PMPM_R(5.0000000000000017e-02);
  a22=(a19+a21);
  a22=casadi_sq(a22);
  a23=(a18*a05);
  a24=(a20*a03);
  a23=(a23+a24);
  a24=PMPM_R(8.6602540378443865e-02);
  a25=(a23+a24);
  a25=casadi_sq(a25);
  a22=(a22+a25);
  a25=(a18*a06);
  a26=(a20*a02);
  a25=(a25-a26);
  a26=(a25+a09);
  a26=casadi_sq(a26);
  a22=(a22+a26);
  a22=pmpm_sqrt(a22);
  a26=(a00-a22);
  res[0][1]=a26;
  a26=-PMPM_R(5.0000000000000044e-02);
  a13=(a26*a13);
  a27=PMPM_R(8.6602540378443837e-02);
  a28=(a27*a15);
  a13=(a13+a28);
  a28=PMPM_R(5.0000000000000044e-02);
  a29=(a13+a28);
  a29=casadi_sq(a29);
  a06=(a26*a06);
  a30=(a27*a02);
  a06=(a06-a30);
  a30=(a06+a09);
  a30=casadi_sq(a30);
  a29=(a29+a30);
  a05=(a26*a05);
  a30=(a27*a03);
  a05=(a05+a30);
  a30=-PMPM_R(8.6602540378443837e-02);
  a31=(a05+a30);
  a31=casadi_sq(a31);
  a29=(a29+a31);
  a29=pmpm_sqrt(a29);
  a00=(a00-a29);
  res[0][2]=a00;
  a16=(a16*a07);
  a00=-PMPM_R(3.3000000000000002e-01);
  a31=(a00*a14);
  a16=(a16+a31);
  a16=(a16/a10);
  a31=(a16*a03);
  a08=(a08*a07);
  a07=(a09*a04);
  a08=(a08+a07);
  a08=(a08/a10);
  a07=(a08*a15);
  a31=(a31+a07);
  a01=(a01*a04);
  a17=(a17*a14);
  a01=(a01+a17);
  a01=(a01/a10);
  a10=(a01*a02);
  a31=(a31-a10);
  res[1][0]=a31;
  a21=(a21*a25);
  a31=(a00*a19);
  a21=(a21+a31);
  a21=(a21/a22);
  a31=(a21*a03);
  a10=(a09*a23);
  a20=(a20*a25);
  a10=(a10+a20);
  a10=(a10/a22);
  a20=(a10*a15);
  a31=(a31+a20);
  a24=(a24*a19);
  a18=(a18*a23);
  a24=(a24+a18);
  a24=(a24/a22);
  a22=(a24*a02);
  a31=(a31-a22);
  res[1][1]=a31;
  a28=(a28*a06);
  a00=(a00*a13);
  a28=(a28+a00);
  a28=(a28/a29);
  a00=(a28*a03);
  a27=(a27*a06);
  a09=(a09*a05);
  a27=(a27+a09);
  a27=(a27/a29);
  a09=(a27*a15);
  a00=(a00+a09);
  a30=(a30*a13);
  a26=(a26*a05);
  a30=(a30+a26);
  a30=(a30/a29);
  a29=(a30*a02);
  a00=(a00-a29);
  res[1][2]=a00;
  a00=(a08*a12);
  a29=(a16*a11);
  a00=(a00-a29);
  res[1][3]=a00;
  a00=(a10*a12);
  a29=(a21*a11);
  a00=(a00-a29);
  res[1][4]=a00;
  a00=(a27*a12);
  a29=(a28*a11);
  a00=(a00-a29);
  res[1][5]=a00;
  res[1][6]=a01;
  res[1][7]=a24;
  res[1][8]=a30;
  res[2][0]=a16;
  res[2][1]=a21;
  res[2][2]=a28;
  res[2][3]=a08;
  res[2][4]=a10;
  res[2][5]=a27;
  res[2][6]=a01;
  res[2][7]=a24;
  res[2][8]=a30;
  res[3][0]=a03;
  res[3][1]=a15;
  a02=(-a02);
  res[3][2]=a02;
  a11=(-a11);
  res[3][3]=a11;
  res[3][4]=a12;
  a12=PMPM_R(0.);
  res[3][5]=a12;
  res[3][6]=a12;
  res[3][7]=a12;
  a12=PMPM_R(1.);
  res[3][8]=a12;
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
  casadi_real a24, a25, a26, a27, a28, a29;
  a00=PMPM_R(1.0000000000000001e-01);
  a01=-PMPM_R(1.0000000000000001e-01);
  a02=arg[0][1];
  a03=pmpm_cos(a02);
  a04=arg[0][0];
  a05=pmpm_sin(a04);
  a06=(a03*a05);
  a07=(a00*a06);
  a08=PMPM_R(6.1232339957367663e-18);
  a02=pmpm_sin(a02);
  a09=(a08*a02);
  a07=(a07-a09);
  a09=(a01*a07);
  a10=-PMPM_R(3.3000000000000002e-01);
  a11=arg[0][2];
  a12=pmpm_cos(a11);
  a04=pmpm_cos(a04);
  a13=(a12*a04);
  a14=(a05*a02);
  a11=pmpm_sin(a11);
  a15=(a14*a11);
  a13=(a13+a15);
  a15=(a00*a13);
  a16=(a03*a11);
  a17=(a08*a16);
  a15=(a15+a17);
  a17=(a10*a15);
  a09=(a09+a17);
  a17=PMPM_R(3.3000000000000002e-01);
  a18=(a07+a17);
  a18=casadi_sq(a18);
  a01=(a15+a01);
  a01=casadi_sq(a01);
  a18=(a18+a01);
  a14=(a14*a12);
  a01=(a04*a11);
  a14=(a14-a01);
  a01=(a00*a14);
  a19=(a03*a12);
  a20=(a08*a19);
  a01=(a01+a20);
  a20=-PMPM_R(6.1232339957367663e-18);
  a21=(a01+a20);
  a21=casadi_sq(a21);
  a18=(a18+a21);
  a18=pmpm_sqrt(a18);
  a09=(a09/a18);
  a21=(a09*a19);
  a08=(a08*a07);
  a07=(a17*a01);
  a08=(a08+a07);
  a08=(a08/a18);
  a07=(a08*a16);
  a21=(a21+a07);
  a01=(a00*a01);
  a20=(a20*a15);
  a01=(a01+a20);
  a01=(a01/a18);
  a18=(a01*a02);
  a21=(a21-a18);
  a18=casadi_sq(a21);
  a18=(a00*a18);
  a20=PMPM_R(2.9999999999999999e-02);
  a18=(a18+a20);
  a15=PMPM_R(5.0000000000000017e-02);
  a07=-PMPM_R(5.0000000000000017e-02);
  a22=(a07*a06);
  a23=-PMPM_R(8.6602540378443865e-02);
  a24=(a23*a02);
  a22=(a22-a24);
  a24=(a15*a22);
  a25=(a07*a13);
  a26=(a23*a16);
  a25=(a25+a26);
  a26=(a10*a25);
  a24=(a24+a26);
  a15=(a25+a15);
  a15=casadi_sq(a15);
  a26=(a07*a14);
  a27=(a23*a19);
  a26=(a26+a27);
  a27=PMPM_R(8.6602540378443865e-02);
  a28=(a26+a27);
  a28=casadi_sq(a28);
  a15=(a15+a28);
  a28=(a22+a17);
  a28=casadi_sq(a28);
  a15=(a15+a28);
  a15=pmpm_sqrt(a15);
  a24=(a24/a15);
  a28=(a24*a19);
  a29=(a17*a26);
  a23=(a23*a22);
  a29=(a29+a23);
  a29=(a29/a15);
  a23=(a29*a16);
  a28=(a28+a23);
  a27=(a27*a25);
  a07=(a07*a26);
  a27=(a27+a07);
  a27=(a27/a15);
  a15=(a27*a02);
  a28=(a28-a15);
  a15=casadi_sq(a28);
  a15=(a00*a15);
  a18=(a18+a15);
  a15=PMPM_R(5.0000000000000044e-02);
  a07=-PMPM_R(5.0000000000000044e-02);
  a26=(a07*a06);
  a25=PMPM_R(8.6602540378443837e-02);
  a23=(a25*a02);
  a26=(a26-a23);
  a23=(a15*a26);
  a13=(a07*a13);
  a22=(a25*a16);
  a13=(a13+a22);
  a10=(a10*a13);
  a23=(a23+a10);
  a15=(a13+a15);
  a15=casadi_sq(a15);
  a10=(a26+a17);
  a10=casadi_sq(a10);
  a15=(a15+a10);
  a14=(a07*a14);
  a10=(a25*a19);
  a14=(a14+a10);
  a10=-PMPM_R(8.6602540378443837e-02);
  a22=(a14+a10);
  a22=casadi_sq(a22);
  a15=(a15+a22);
  a15=pmpm_sqrt(a15);
  a23=(a23/a15);
  a19=(a23*a19);
  a25=(a25*a26);
  a17=(a17*a14);
  a25=(a25+a17);
  a25=(a25/a15);
  a16=(a25*a16);
  a19=(a19+a16);
  a10=(a10*a13);
  a07=(a07*a14);
  a10=(a10+a07);
  a10=(a10/a15);
  a15=(a10*a02);
  a19=(a19-a15);
  a15=casadi_sq(a19);
  a15=(a00*a15);
  a18=(a18+a15);
  res[0][0]=a18;
  a08=(a08*a12);
  a09=(a09*a11);
  a08=(a08-a09);
  a21=(a00*a21);
  a09=(a08*a21);
  a29=(a29*a12);
  a24=(a24*a11);
  a29=(a29-a24);
  a28=(a00*a28);
  a24=(a29*a28);
  a09=(a09+a24);
  a25=(a25*a12);
  a23=(a23*a11);
  a25=(a25-a23);
  a19=(a00*a19);
  a23=(a25*a19);
  a09=(a09+a23);
  res[0][1]=a09;
  a21=(a21*a01);
  a23=(a20*a02);
  a21=(a21-a23);
  a28=(a28*a27);
  a21=(a21+a28);
  a19=(a19*a10);
  a21=(a21+a19);
  res[0][2]=a21;
  res[0][3]=a09;
  a09=casadi_sq(a08);
  a09=(a00*a09);
  a19=casadi_sq(a04);
  a19=(a20*a19);
  a09=(a09+a19);
  a19=casadi_sq(a29);
  a19=(a00*a19);
  a09=(a09+a19);
  a19=casadi_sq(a25);
  a19=(a00*a19);
  a09=(a09+a19);
  a19=PMPM_R(2.0000000000000000e-02);
  a28=casadi_sq(a05);
  a28=(a19*a28);
  a09=(a09+a28);
  res[0][4]=a09;
  a09=(a00*a01);
  a08=(a08*a09);
  a09=(a20*a04);
  a09=(a09*a06);
  a08=(a08+a09);
  a09=(a00*a27);
  a29=(a29*a09);
  a08=(a08+a29);
  a29=(a00*a10);
  a25=(a25*a29);
  a08=(a08+a25);
  a05=(a19*a05);
  a03=(a03*a04);
  a05=(a05*a03);
  a08=(a08-a05);
  res[0][5]=a08;
  res[0][6]=a21;
  res[0][7]=a08;
  a01=casadi_sq(a01);
  a01=(a00*a01);
  a02=casadi_sq(a02);
  a02=(a20*a02);
  a06=casadi_sq(a06);
  a20=(a20*a06);
  a02=(a02+a20);
  a01=(a01+a02);
  a27=casadi_sq(a27);
  a27=(a00*a27);
  a01=(a01+a27);
  a10=casadi_sq(a10);
  a00=(a00*a10);
  a01=(a01+a00);
  a03=casadi_sq(a03);
  a19=(a19*a03);
  a01=(a01+a19);
  res[0][8]=a01;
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
  a0=PMPM_R(5.8802198075189646e-04);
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
  a0=PMPM_R(4.9377420114420281e-03);
  a2=(a0*a2);
  a6=-PMPM_R(1.9600732691729883e-03);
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
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33;
  a00=PMPM_R(8.4134049999999988e+04);
  a01=arg[5][0];
  a01=(a00*a01);
  a02=arg[3][0];
  a01=(a01*a02);
  a02=-PMPM_R(1.0000000000000001e-01);
  a03=PMPM_R(1.0000000000000001e-01);
  a04=arg[0][1];
  a05=pmpm_cos(a04);
  a06=arg[0][0];
  a07=pmpm_sin(a06);
  a08=(a05*a07);
  a09=(a03*a08);
  a10=PMPM_R(6.1232339957367663e-18);
  a04=pmpm_sin(a04);
  a11=(a10*a04);
  a09=(a09-a11);
  a11=(a02*a09);
  a12=-PMPM_R(3.3000000000000002e-01);
  a13=arg[0][2];
  a14=pmpm_cos(a13);
  a06=pmpm_cos(a06);
  a15=(a14*a06);
  a07=(a07*a04);
  a13=pmpm_sin(a13);
  a16=(a07*a13);
  a15=(a15+a16);
  a16=(a03*a15);
  a17=(a05*a13);
  a18=(a10*a17);
  a16=(a16+a18);
  a18=(a12*a16);
  a11=(a11+a18);
  a18=PMPM_R(3.3000000000000002e-01);
  a19=(a09+a18);
  a19=casadi_sq(a19);
  a02=(a16+a02);
  a02=casadi_sq(a02);
  a19=(a19+a02);
  a07=(a07*a14);
  a06=(a06*a13);
  a07=(a07-a06);
  a06=(a03*a07);
  a05=(a05*a14);
  a02=(a10*a05);
  a06=(a06+a02);
  a02=-PMPM_R(6.1232339957367663e-18);
  a20=(a06+a02);
  a20=casadi_sq(a20);
  a19=(a19+a20);
  a19=pmpm_sqrt(a19);
  a11=(a11/a19);
  a20=(a11*a05);
  a10=(a10*a09);
  a09=(a18*a06);
  a10=(a10+a09);
  a10=(a10/a19);
  a09=(a10*a17);
  a20=(a20+a09);
  a03=(a03*a06);
  a02=(a02*a16);
  a03=(a03+a02);
  a03=(a03/a19);
  a02=(a03*a04);
  a20=(a20-a02);
  a02=arg[1][0];
  a20=(a20*a02);
  a16=arg[1][2];
  a03=(a03*a16);
  a20=(a20+a03);
  a10=(a10*a14);
  a11=(a11*a13);
  a10=(a10-a11);
  a11=arg[1][1];
  a10=(a10*a11);
  a20=(a20+a10);
  a10=PMPM_R(4.9377420114420281e-03);
  a03=PMPM_R(1.);
  a06=PMPM_R(3.3333333333333335e+00);
  a09=PMPM_R(3.5999999999999999e-01);
  a19=(a09-a19);
  a19=(a06*a19);
  a19=(a03-a19);
  a21=casadi_sq(a19);
  a22=(a10*a21);
  a23=-PMPM_R(1.9600732691729883e-03);
  a22=(a22+a23);
  a20=(a20*a22);
  a22=arg[4][0];
  a20=(a20*a22);
  a22=PMPM_R(101325.);
  a24=arg[2][0];
  a24=(a22+a24);
  a20=(a20*a24);
  a01=(a01-a20);
  a20=PMPM_R(5.8802198075189646e-04);
  a19=(a20*a19);
  a24=-PMPM_R(8.3972065213075830e-01);
  a21=(a24*a21);
  a21=(a21+a03);
  a19=(a19*a21);
  a21=PMPM_R(1.0000000000000001e-05);
  a19=(a19+a21);
  a01=(a01/a19);
  res[0][0]=a01;
  a01=arg[5][1];
  a01=(a00*a01);
  a19=arg[3][1];
  a01=(a01*a19);
  a19=PMPM_R(5.0000000000000017e-02);
  a25=-PMPM_R(5.0000000000000017e-02);
  a26=(a25*a08);
  a27=-PMPM_R(8.6602540378443865e-02);
  a28=(a27*a04);
  a26=(a26-a28);
  a28=(a19*a26);
  a29=(a25*a15);
  a30=(a27*a17);
  a29=(a29+a30);
  a30=(a12*a29);
  a28=(a28+a30);
  a19=(a29+a19);
  a19=casadi_sq(a19);
  a30=(a25*a07);
  a31=(a27*a05);
  a30=(a30+a31);
  a31=PMPM_R(8.6602540378443865e-02);
  a32=(a30+a31);
  a32=casadi_sq(a32);
  a19=(a19+a32);
  a32=(a26+a18);
  a32=casadi_sq(a32);
  a19=(a19+a32);
  a19=pmpm_sqrt(a19);
  a28=(a28/a19);
  a32=(a28*a05);
  a33=(a18*a30);
  a27=(a27*a26);
  a33=(a33+a27);
  a33=(a33/a19);
  a27=(a33*a17);
  a32=(a32+a27);
  a31=(a31*a29);
  a25=(a25*a30);
  a31=(a31+a25);
  a31=(a31/a19);
  a25=(a31*a04);
  a32=(a32-a25);
  a32=(a32*a02);
  a31=(a31*a16);
  a32=(a32+a31);
  a33=(a33*a14);
  a28=(a28*a13);
  a33=(a33-a28);
  a33=(a33*a11);
  a32=(a32+a33);
  a19=(a09-a19);
  a19=(a06*a19);
  a19=(a03-a19);
  a33=casadi_sq(a19);
  a28=(a10*a33);
  a28=(a28+a23);
  a32=(a32*a28);
  a28=arg[4][1];
  a32=(a32*a28);
  a28=arg[2][1];
  a28=(a22+a28);
  a32=(a32*a28);
  a01=(a01-a32);
  a19=(a20*a19);
  a33=(a24*a33);
  a33=(a33+a03);
  a19=(a19*a33);
  a19=(a19+a21);
  a01=(a01/a19);
  res[0][1]=a01;
  a01=arg[5][2];
  a00=(a00*a01);
  a01=arg[3][2];
  a00=(a00*a01);
  a01=PMPM_R(5.0000000000000044e-02);
  a19=-PMPM_R(5.0000000000000044e-02);
  a08=(a19*a08);
  a33=PMPM_R(8.6602540378443837e-02);
  a32=(a33*a04);
  a08=(a08-a32);
  a32=(a01*a08);
  a15=(a19*a15);
  a28=(a33*a17);
  a15=(a15+a28);
  a12=(a12*a15);
  a32=(a32+a12);
  a01=(a15+a01);
  a01=casadi_sq(a01);
  a12=(a08+a18);
  a12=casadi_sq(a12);
  a01=(a01+a12);
  a07=(a19*a07);
  a12=(a33*a05);
  a07=(a07+a12);
  a12=-PMPM_R(8.6602540378443837e-02);
  a28=(a07+a12);
  a28=casadi_sq(a28);
  a01=(a01+a28);
  a01=pmpm_sqrt(a01);
  a32=(a32/a01);
  a05=(a32*a05);
  a33=(a33*a08);
  a18=(a18*a07);
  a33=(a33+a18);
  a33=(a33/a01);
  a17=(a33*a17);
  a05=(a05+a17);
  a12=(a12*a15);
  a19=(a19*a07);
  a12=(a12+a19);
  a12=(a12/a01);
  a04=(a12*a04);
  a05=(a05-a04);
  a05=(a05*a02);
  a12=(a12*a16);
  a05=(a05+a12);
  a33=(a33*a14);
  a32=(a32*a13);
  a33=(a33-a32);
  a33=(a33*a11);
  a05=(a05+a33);
  a09=(a09-a01);
  a06=(a06*a09);
  a06=(a03-a06);
  a09=casadi_sq(a06);
  a10=(a10*a09);
  a10=(a10+a23);
  a05=(a05*a10);
  a10=arg[4][2];
  a05=(a05*a10);
  a10=arg[2][2];
  a22=(a22+a10);
  a05=(a05*a22);
  a00=(a00-a05);
  a20=(a20*a06);
  a24=(a24*a09);
  a24=(a24+a03);
  a20=(a20*a24);
  a20=(a20+a21);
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
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91, a92, a93;
  a00=-PMPM_R(1.0000000000000001e-01);
  a01=PMPM_R(1.0000000000000001e-01);
  a02=arg[0][1];
  a03=pmpm_cos(a02);
  a04=arg[0][0];
  a05=pmpm_sin(a04);
  a06=(a03*a05);
  a07=(a01*a06);
  a08=PMPM_R(6.1232339957367663e-18);
  a02=pmpm_sin(a02);
  a09=(a08*a02);
  a07=(a07-a09);
  a09=(a00*a07);
  a10=-PMPM_R(3.3000000000000002e-01);
  a11=arg[0][2];
  a12=pmpm_cos(a11);
  a04=pmpm_cos(a04);
  a13=(a12*a04);
  a11=pmpm_sin(a11);
  a14=(a11*a05);
  a15=(a14*a02);
  a15=(a13+a15);
  a16=(a01*a15);
  a17=(a03*a11);
  a18=(a08*a17);
  a16=(a16+a18);
  a18=(a10*a16);
  a09=(a09+a18);
  a18=PMPM_R(3.3000000000000002e-01);
  a19=(a07+a18);
  a20=casadi_sq(a19);
  a21=(a16+a00);
  a22=casadi_sq(a21);
  a20=(a20+a22);
  a22=(a12*a05);
  a23=(a22*a02);
  a24=(a04*a11);
  a23=(a23-a24);
  a25=(a01*a23);
  a26=(a03*a12);
  a27=(a08*a26);
  a25=(a25+a27);
  a27=-PMPM_R(6.1232339957367663e-18);
  a28=(a25+a27);
  a29=casadi_sq(a28);
  a20=(a20+a29);
  a29=pmpm_sqrt(a20);
  a30=(a09/a29);
  a31=(a30*a26);
  a07=(a08*a07);
  a32=(a18*a25);
  a07=(a07+a32);
  a32=(a07/a29);
  a33=(a32*a17);
  a31=(a31+a33);
  a25=(a01*a25);
  a16=(a27*a16);
  a25=(a25+a16);
  a16=(a25/a29);
  a33=(a16*a02);
  a31=(a31-a33);
  a33=PMPM_R(8473.);
  a34=PMPM_R(3.3333333333333335e+00);
  a35=PMPM_R(3.5999999999999999e-01);
  a36=(a35-a29);
  a37=(a34*a36);
  a38=casadi_sq(a37);
  a38=(a33*a38);
  a39=-PMPM_R(2.9500000000000000e+01);
  a38=(a38+a39);
  a40=-PMPM_R(10440.);
  a41=(a40*a36);
  a38=(a38+a41);
  a41=PMPM_R(4.2700000000000004e-03);
  a42=PMPM_R(1.);
  a37=(a42-a37);
  a43=casadi_sq(a37);
  a44=(a41*a43);
  a45=-PMPM_R(1.6999999999999999e-03);
  a44=(a44+a45);
  a46=arg[2][0];
  a47=(a44*a46);
  a38=(a38+a47);
  a47=(a31*a38);
  a48=PMPM_R(5.0000000000000017e-02);
  a49=-PMPM_R(5.0000000000000017e-02);
  a50=(a49*a06);
  a51=-PMPM_R(8.6602540378443865e-02);
  a52=(a51*a02);
  a50=(a50-a52);
  a52=(a48*a50);
  a53=(a49*a15);
  a54=(a51*a17);
  a53=(a53+a54);
  a54=(a10*a53);
  a52=(a52+a54);
  a54=(a53+a48);
  a55=casadi_sq(a54);
  a56=(a49*a23);
  a57=(a51*a26);
  a56=(a56+a57);
  a57=PMPM_R(8.6602540378443865e-02);
  a58=(a56+a57);
  a59=casadi_sq(a58);
  a55=(a55+a59);
  a59=(a50+a18);
  a60=casadi_sq(a59);
  a55=(a55+a60);
  a60=pmpm_sqrt(a55);
  a61=(a52/a60);
  a62=(a61*a26);
  a63=(a18*a56);
  a50=(a51*a50);
  a63=(a63+a50);
  a50=(a63/a60);
  a64=(a50*a17);
  a62=(a62+a64);
  a53=(a57*a53);
  a56=(a49*a56);
  a53=(a53+a56);
  a56=(a53/a60);
  a64=(a56*a02);
  a62=(a62-a64);
  a64=(a35-a60);
  a65=(a34*a64);
  a66=casadi_sq(a65);
  a66=(a33*a66);
  a66=(a66+a39);
  a67=(a40*a64);
  a66=(a66+a67);
  a65=(a42-a65);
  a67=casadi_sq(a65);
  a68=(a41*a67);
  a68=(a68+a45);
  a69=arg[2][1];
  a70=(a68*a69);
  a66=(a66+a70);
  a70=(a62*a66);
  a47=(a47+a70);
  a70=PMPM_R(5.0000000000000044e-02);
  a71=-PMPM_R(5.0000000000000044e-02);
  a06=(a71*a06);
  a72=PMPM_R(8.6602540378443837e-02);
  a73=(a72*a02);
  a06=(a06-a73);
  a73=(a70*a06);
  a74=(a71*a15);
  a75=(a72*a17);
  a74=(a74+a75);
  a10=(a10*a74);
  a73=(a73+a10);
  a10=(a74+a70);
  a75=casadi_sq(a10);
  a76=(a06+a18);
  a77=casadi_sq(a76);
  a75=(a75+a77);
  a77=(a71*a23);
  a78=(a72*a26);
  a77=(a77+a78);
  a78=-PMPM_R(8.6602540378443837e-02);
  a79=(a77+a78);
  a80=casadi_sq(a79);
  a75=(a75+a80);
  a80=pmpm_sqrt(a75);
  a81=(a73/a80);
  a82=(a81*a26);
  a06=(a72*a06);
  a83=(a18*a77);
  a06=(a06+a83);
  a83=(a06/a80);
  a84=(a83*a17);
  a82=(a82+a84);
  a74=(a78*a74);
  a77=(a71*a77);
  a74=(a74+a77);
  a77=(a74/a80);
  a84=(a77*a02);
  a82=(a82-a84);
  a35=(a35-a80);
  a34=(a34*a35);
  a84=casadi_sq(a34);
  a33=(a33*a84);
  a33=(a33+a39);
  a39=(a40*a35);
  a33=(a33+a39);
  a34=(a42-a34);
  a39=casadi_sq(a34);
  a41=(a41*a39);
  a41=(a41+a45);
  a45=arg[2][2];
  a84=(a41*a45);
  a33=(a33+a84);
  a84=(a82*a33);
  a47=(a47+a84);
  res[0][0]=a47;
  a47=(a32*a12);
  a84=(a30*a11);
  a47=(a47-a84);
  a84=(a47*a38);
  a85=(a50*a12);
  a86=(a61*a11);
  a85=(a85-a86);
  a86=(a85*a66);
  a84=(a84+a86);
  a86=(a83*a12);
  a87=(a81*a11);
  a86=(a86-a87);
  a87=(a86*a33);
  a84=(a84+a87);
  res[0][1]=a84;
  a84=PMPM_R(3.3333333333333331e-01);
  a87=(a84*a38);
  a88=(a84*a66);
  a87=(a87+a88);
  a88=(a84*a33);
  a87=(a87+a88);
  res[0][2]=a87;
  a04=(a03*a04);
  a87=arg[1][0];
  a04=(a04*a87);
  a88=arg[1][1];
  a89=(a02*a88);
  a90=(a89*a05);
  a04=(a04-a90);
  a90=(a01*a04);
  a03=(a03*a88);
  a91=(a08*a03);
  a90=(a90-a91);
  a91=(a90/a29);
  a00=(a00*a91);
  a21=(a21/a29);
  a05=(a05*a88);
  a92=(a05*a17);
  a93=arg[1][2];
  a23=(a23*a93);
  a92=(a92+a23);
  a24=(a24*a02);
  a24=(a24-a22);
  a24=(a24*a87);
  a92=(a92+a24);
  a24=(a01*a92);
  a22=(a26*a93);
  a23=(a89*a11);
  a22=(a22-a23);
  a23=(a08*a22);
  a24=(a24+a23);
  a21=(a21*a24);
  a19=(a19/a29);
  a19=(a19*a90);
  a21=(a21+a19);
  a28=(a28/a29);
  a05=(a26*a05);
  a13=(a13*a02);
  a14=(a14+a13);
  a14=(a14*a87);
  a05=(a05+a14);
  a15=(a15*a93);
  a05=(a05-a15);
  a15=(a01*a05);
  a89=(a89*a12);
  a14=(a17*a93);
  a89=(a89+a14);
  a14=(a08*a89);
  a15=(a15-a14);
  a28=(a28*a15);
  a21=(a21+a28);
  a21=(a21/a20);
  a09=(a21*a09);
  a00=(a00-a09);
  a09=(a18/a29);
  a20=(a09*a24);
  a00=(a00-a20);
  a20=(a00*a26);
  a08=(a08*a91);
  a07=(a21*a07);
  a08=(a08-a07);
  a09=(a09*a15);
  a08=(a08+a09);
  a09=(a08*a17);
  a20=(a20+a09);
  a01=(a01*a15);
  a01=(a01/a29);
  a21=(a21*a25);
  a01=(a01-a21);
  a27=(a27*a24);
  a27=(a27/a29);
  a01=(a01+a27);
  a27=(a01*a02);
  a20=(a20-a27);
  a27=(a30*a89);
  a20=(a20-a27);
  a27=(a32*a22);
  a20=(a20+a27);
  a27=(a16*a03);
  a20=(a20-a27);
  a27=(a20*a38);
  a29=(a49*a04);
  a24=(a51*a03);
  a29=(a29-a24);
  a24=(a29/a60);
  a48=(a48*a24);
  a54=(a54/a60);
  a21=(a49*a92);
  a25=(a51*a22);
  a21=(a21+a25);
  a54=(a54*a21);
  a58=(a58/a60);
  a25=(a49*a05);
  a15=(a51*a89);
  a25=(a25-a15);
  a58=(a58*a25);
  a54=(a54+a58);
  a59=(a59/a60);
  a59=(a59*a29);
  a54=(a54+a59);
  a54=(a54/a55);
  a52=(a54*a52);
  a48=(a48-a52);
  a52=(a18/a60);
  a55=(a52*a21);
  a48=(a48-a55);
  a55=(a48*a26);
  a51=(a51*a24);
  a63=(a54*a63);
  a51=(a51-a63);
  a52=(a52*a25);
  a51=(a51+a52);
  a52=(a51*a17);
  a55=(a55+a52);
  a57=(a57*a21);
  a57=(a57/a60);
  a54=(a54*a53);
  a57=(a57-a54);
  a49=(a49*a25);
  a49=(a49/a60);
  a57=(a57+a49);
  a49=(a57*a02);
  a55=(a55-a49);
  a49=(a61*a89);
  a55=(a55-a49);
  a49=(a50*a22);
  a55=(a55+a49);
  a49=(a56*a03);
  a55=(a55-a49);
  a49=(a55*a66);
  a27=(a27+a49);
  a04=(a71*a04);
  a49=(a72*a03);
  a04=(a04-a49);
  a49=(a04/a80);
  a70=(a70*a49);
  a10=(a10/a80);
  a92=(a71*a92);
  a60=(a72*a22);
  a92=(a92+a60);
  a10=(a10*a92);
  a76=(a76/a80);
  a76=(a76*a04);
  a10=(a10+a76);
  a79=(a79/a80);
  a05=(a71*a05);
  a76=(a72*a89);
  a05=(a05-a76);
  a79=(a79*a05);
  a10=(a10+a79);
  a10=(a10/a75);
  a73=(a10*a73);
  a70=(a70-a73);
  a18=(a18/a80);
  a73=(a18*a92);
  a70=(a70-a73);
  a26=(a70*a26);
  a72=(a72*a49);
  a06=(a10*a06);
  a72=(a72-a06);
  a18=(a18*a05);
  a72=(a72+a18);
  a17=(a72*a17);
  a26=(a26+a17);
  a78=(a78*a92);
  a78=(a78/a80);
  a10=(a10*a74);
  a78=(a78-a10);
  a71=(a71*a05);
  a71=(a71/a80);
  a78=(a78+a71);
  a02=(a78*a02);
  a26=(a26-a02);
  a89=(a81*a89);
  a26=(a26-a89);
  a22=(a83*a22);
  a26=(a26+a22);
  a03=(a77*a03);
  a26=(a26-a03);
  a03=(a26*a33);
  a27=(a27+a03);
  a03=(a31*a87);
  a16=(a16*a93);
  a03=(a03+a16);
  a16=(a47*a88);
  a03=(a03+a16);
  a16=PMPM_R(1.8828888888888891e+05);
  a36=(a16*a36);
  a36=(a36+a40);
  a22=-PMPM_R(2.8466666666666671e-02);
  a89=(a22*a37);
  a89=(a89*a46);
  a36=(a36+a89);
  a36=(a03*a36);
  a89=(a36*a31);
  a27=(a27+a89);
  a89=(a62*a87);
  a56=(a56*a93);
  a89=(a89+a56);
  a56=(a85*a88);
  a89=(a89+a56);
  a64=(a16*a64);
  a64=(a64+a40);
  a56=(a22*a65);
  a56=(a56*a69);
  a64=(a64+a56);
  a64=(a89*a64);
  a56=(a64*a62);
  a27=(a27+a56);
  a87=(a82*a87);
  a77=(a77*a93);
  a87=(a87+a77);
  a88=(a86*a88);
  a87=(a87+a88);
  a16=(a16*a35);
  a16=(a16+a40);
  a22=(a22*a34);
  a22=(a22*a45);
  a16=(a16+a22);
  a16=(a87*a16);
  a22=(a16*a82);
  a27=(a27+a22);
  a22=PMPM_R(4.9377420114420281e-03);
  a40=(a22*a43);
  a35=-PMPM_R(1.9600732691729883e-03);
  a40=(a40+a35);
  a03=(a03*a40);
  a40=PMPM_R(5.8802198075189646e-04);
  a37=(a40*a37);
  a88=-PMPM_R(8.3972065213075830e-01);
  a43=(a88*a43);
  a43=(a43+a42);
  a37=(a37*a43);
  a43=PMPM_R(1.0000000000000001e-05);
  a37=(a37+a43);
  a03=(a03/a37);
  a77=PMPM_R(101325.);
  a46=(a77+a46);
  a03=(a03*a46);
  a03=(a03*a44);
  a46=(a03*a31);
  a56=arg[4][0];
  a02=(a46*a56);
  a02=(a27-a02);
  a71=(a22*a67);
  a71=(a71+a35);
  a89=(a89*a71);
  a65=(a40*a65);
  a67=(a88*a67);
  a67=(a67+a42);
  a65=(a65*a67);
  a65=(a65+a43);
  a89=(a89/a65);
  a69=(a77+a69);
  a89=(a89*a69);
  a89=(a89*a68);
  a69=(a89*a62);
  a67=arg[4][1];
  a71=(a69*a67);
  a02=(a02-a71);
  a22=(a22*a39);
  a22=(a22+a35);
  a87=(a87*a22);
  a40=(a40*a34);
  a88=(a88*a39);
  a88=(a88+a42);
  a40=(a40*a88);
  a40=(a40+a43);
  a87=(a87/a40);
  a77=(a77+a45);
  a87=(a87*a77);
  a87=(a87*a41);
  a77=(a87*a82);
  a45=arg[4][2];
  a43=(a77*a45);
  a02=(a02-a43);
  res[1][0]=a02;
  a08=(a08*a12);
  a00=(a00*a11);
  a08=(a08-a00);
  a00=(a12*a93);
  a30=(a30*a00);
  a08=(a08-a30);
  a93=(a11*a93);
  a32=(a32*a93);
  a08=(a08-a32);
  a38=(a08*a38);
  a51=(a51*a12);
  a48=(a48*a11);
  a51=(a51-a48);
  a61=(a61*a00);
  a51=(a51-a61);
  a50=(a50*a93);
  a51=(a51-a50);
  a66=(a51*a66);
  a38=(a38+a66);
  a72=(a72*a12);
  a70=(a70*a11);
  a72=(a72-a70);
  a81=(a81*a00);
  a72=(a72-a81);
  a83=(a83*a93);
  a72=(a72-a83);
  a33=(a72*a33);
  a38=(a38+a33);
  a33=(a36*a47);
  a38=(a38+a33);
  a33=(a64*a85);
  a38=(a38+a33);
  a33=(a16*a86);
  a38=(a38+a33);
  a33=(a03*a47);
  a83=(a33*a56);
  a83=(a38-a83);
  a93=(a89*a85);
  a81=(a93*a67);
  a83=(a83-a81);
  a81=(a87*a86);
  a00=(a81*a45);
  a83=(a83-a00);
  res[1][1]=a83;
  a36=(a84*a36);
  a64=(a84*a64);
  a36=(a36+a64);
  a16=(a84*a16);
  a36=(a36+a16);
  a16=-PMPM_R(3.3333333333333331e-01);
  a03=(a16*a03);
  a56=(a03*a56);
  a56=(a36+a56);
  a89=(a16*a89);
  a67=(a89*a67);
  a56=(a56+a67);
  a16=(a16*a87);
  a45=(a16*a45);
  a56=(a56+a45);
  res[1][2]=a56;
  a56=PMPM_R(8.4134049999999988e+04);
  a37=(a56/a37);
  a37=(a37*a44);
  a44=arg[4][3];
  a44=(a37*a44);
  a45=(a31*a44);
  res[2][0]=a45;
  a45=(a47*a44);
  res[2][1]=a45;
  a44=(a84*a44);
  res[2][2]=a44;
  a65=(a56/a65);
  a65=(a65*a68);
  a68=arg[4][4];
  a68=(a65*a68);
  a44=(a62*a68);
  res[2][3]=a44;
  a44=(a85*a68);
  res[2][4]=a44;
  a68=(a84*a68);
  res[2][5]=a68;
  a56=(a56/a40);
  a56=(a56*a41);
  a41=arg[4][5];
  a41=(a56*a41);
  a40=(a82*a41);
  res[2][6]=a40;
  a40=(a86*a41);
  res[2][7]=a40;
  a41=(a84*a41);
  res[2][8]=a41;
  res[3][0]=a27;
  res[3][1]=a38;
  res[3][2]=a36;
  a46=(-a46);
  res[4][0]=a46;
  a33=(-a33);
  res[4][1]=a33;
  res[4][2]=a03;
  a69=(-a69);
  res[4][3]=a69;
  a93=(-a93);
  res[4][4]=a93;
  res[4][5]=a89;
  a77=(-a77);
  res[4][6]=a77;
  a81=(-a81);
  res[4][7]=a81;
  res[4][8]=a16;
  a16=arg[3][0];
  a37=(a37*a16);
  a16=(a31*a37);
  res[4][9]=a16;
  a16=(a47*a37);
  res[4][10]=a16;
  a37=(a84*a37);
  res[4][11]=a37;
  a37=arg[3][1];
  a65=(a65*a37);
  a37=(a62*a65);
  res[4][12]=a37;
  a37=(a85*a65);
  res[4][13]=a37;
  a65=(a84*a65);
  res[4][14]=a65;
  a65=arg[3][2];
  a56=(a56*a65);
  a65=(a82*a56);
  res[4][15]=a65;
  a65=(a86*a56);
  res[4][16]=a65;
  a56=(a84*a56);
  res[4][17]=a56;
  res[4][18]=a42;
  a56=PMPM_R(0.);
  res[4][19]=a56;
  res[4][20]=a56;
  res[4][21]=a56;
  res[4][22]=a42;
  res[4][23]=a56;
  res[4][24]=a56;
  res[4][25]=a56;
  res[4][26]=a42;
  res[5][0]=a31;
  res[5][1]=a47;
  res[5][2]=a84;
  res[5][3]=a62;
  res[5][4]=a85;
  res[5][5]=a84;
  res[5][6]=a82;
  res[5][7]=a86;
  res[5][8]=a84;
  res[6][0]=a20;
  res[6][1]=a55;
  res[6][2]=a26;
  res[6][3]=a08;
  res[6][4]=a51;
  res[6][5]=a72;
  res[6][6]=a01;
  res[6][7]=a57;
  res[6][8]=a78;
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
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  a00=-PMPM_R(3.3333333333333331e-01);
  a01=PMPM_R(8.6602540378443837e-02);
  a02=-PMPM_R(5.0000000000000044e-02);
  a03=arg[0][1];
  a04=pmpm_cos(a03);
  a05=arg[0][0];
  a06=pmpm_sin(a05);
  a07=(a04*a06);
  a08=(a02*a07);
  a03=pmpm_sin(a03);
  a09=(a01*a03);
  a08=(a08-a09);
  a09=(a01*a08);
  a10=PMPM_R(3.3000000000000002e-01);
  a06=(a06*a03);
  a11=arg[0][2];
  a12=pmpm_cos(a11);
  a13=(a06*a12);
  a05=pmpm_cos(a05);
  a11=pmpm_sin(a11);
  a14=(a05*a11);
  a13=(a13-a14);
  a14=(a02*a13);
  a15=(a04*a12);
  a16=(a01*a15);
  a14=(a14+a16);
  a16=(a10*a14);
  a09=(a09+a16);
  a05=(a12*a05);
  a06=(a06*a11);
  a05=(a05+a06);
  a06=(a02*a05);
  a04=(a04*a11);
  a01=(a01*a04);
  a06=(a06+a01);
  a01=PMPM_R(5.0000000000000044e-02);
  a16=(a06+a01);
  a16=casadi_sq(a16);
  a17=(a08+a10);
  a17=casadi_sq(a17);
  a16=(a16+a17);
  a17=-PMPM_R(8.6602540378443837e-02);
  a18=(a14+a17);
  a18=casadi_sq(a18);
  a16=(a16+a18);
  a16=pmpm_sqrt(a16);
  a09=(a09/a16);
  a18=(a09*a12);
  a01=(a01*a08);
  a08=-PMPM_R(3.3000000000000002e-01);
  a19=(a08*a06);
  a01=(a01+a19);
  a01=(a01/a16);
  a19=(a01*a11);
  a18=(a18-a19);
  a19=(a00*a18);
  a20=PMPM_R(3.3333333333333331e-01);
  a21=-PMPM_R(5.0000000000000017e-02);
  a22=(a21*a13);
  a23=-PMPM_R(8.6602540378443865e-02);
  a24=(a23*a15);
  a22=(a22+a24);
  a24=(a10*a22);
  a25=(a21*a07);
  a26=(a23*a03);
  a25=(a25-a26);
  a26=(a23*a25);
  a24=(a24+a26);
  a26=(a21*a05);
  a23=(a23*a04);
  a26=(a26+a23);
  a23=PMPM_R(5.0000000000000017e-02);
  a27=(a26+a23);
  a27=casadi_sq(a27);
  a28=PMPM_R(8.6602540378443865e-02);
  a29=(a22+a28);
  a29=casadi_sq(a29);
  a27=(a27+a29);
  a29=(a25+a10);
  a29=casadi_sq(a29);
  a27=(a27+a29);
  a27=pmpm_sqrt(a27);
  a24=(a24/a27);
  a29=(a24*a12);
  a23=(a23*a25);
  a25=(a08*a26);
  a23=(a23+a25);
  a23=(a23/a27);
  a25=(a23*a11);
  a29=(a29-a25);
  a25=(a20*a29);
  a30=(a19+a25);
  a31=-PMPM_R(1.0000000000000001e-01);
  a32=PMPM_R(1.0000000000000001e-01);
  a07=(a32*a07);
  a33=PMPM_R(6.1232339957367663e-18);
  a34=(a33*a03);
  a07=(a07-a34);
  a34=(a31*a07);
  a05=(a32*a05);
  a35=(a33*a04);
  a05=(a05+a35);
  a08=(a08*a05);
  a34=(a34+a08);
  a08=(a07+a10);
  a08=casadi_sq(a08);
  a31=(a05+a31);
  a31=casadi_sq(a31);
  a08=(a08+a31);
  a13=(a32*a13);
  a31=(a33*a15);
  a13=(a13+a31);
  a31=-PMPM_R(6.1232339957367663e-18);
  a35=(a13+a31);
  a35=casadi_sq(a35);
  a08=(a08+a35);
  a08=pmpm_sqrt(a08);
  a34=(a34/a08);
  a35=(a34*a15);
  a33=(a33*a07);
  a10=(a10*a13);
  a33=(a33+a10);
  a33=(a33/a08);
  a10=(a33*a04);
  a35=(a35+a10);
  a32=(a32*a13);
  a31=(a31*a05);
  a32=(a32+a31);
  a32=(a32/a08);
  a32=(a32*a03);
  a35=(a35-a32);
  a32=(a30*a35);
  a33=(a33*a12);
  a34=(a34*a11);
  a33=(a33-a34);
  a34=(a20*a33);
  a19=(a19+a34);
  a23=(a23*a15);
  a24=(a24*a04);
  a23=(a23+a24);
  a28=(a28*a26);
  a21=(a21*a22);
  a28=(a28+a21);
  a28=(a28/a27);
  a28=(a28*a03);
  a23=(a23-a28);
  a28=(a19*a23);
  a32=(a32-a28);
  a34=(a34-a25);
  a01=(a01*a15);
  a09=(a09*a04);
  a01=(a01+a09);
  a17=(a17*a06);
  a02=(a02*a14);
  a17=(a17+a02);
  a17=(a17/a16);
  a17=(a17*a03);
  a01=(a01-a17);
  a17=(a34*a01);
  a32=(a32+a17);
  a30=(a30/a32);
  a17=arg[1][0];
  a30=(a30*a17);
  a03=PMPM_R(8473.);
  a02=PMPM_R(3.3333333333333335e+00);
  a14=PMPM_R(3.5999999999999999e-01);
  a08=(a14-a08);
  a06=(a02*a08);
  a09=casadi_sq(a06);
  a09=(a03*a09);
  a04=-PMPM_R(2.9500000000000000e+01);
  a09=(a09+a04);
  a15=-PMPM_R(10440.);
  a08=(a15*a08);
  a09=(a09+a08);
  a30=(a30-a09);
  a00=(a00*a01);
  a09=(a20*a23);
  a08=(a00+a09);
  a08=(a08/a32);
  a25=arg[1][1];
  a08=(a08*a25);
  a30=(a30-a08);
  a08=(a23*a18);
  a28=(a29*a01);
  a08=(a08-a28);
  a08=(a08/a32);
  a28=arg[1][2];
  a08=(a08*a28);
  a30=(a30+a08);
  a08=PMPM_R(4.2700000000000004e-03);
  a21=PMPM_R(1.);
  a06=(a21-a06);
  a06=casadi_sq(a06);
  a06=(a08*a06);
  a22=-PMPM_R(1.6999999999999999e-03);
  a06=(a06+a22);
  a30=(a30/a06);
  res[0][0]=a30;
  a20=(a20*a35);
  a00=(a00+a20);
  a00=(a00/a32);
  a00=(a00*a25);
  a19=(a19/a32);
  a19=(a19*a17);
  a27=(a14-a27);
  a30=(a02*a27);
  a06=casadi_sq(a30);
  a06=(a03*a06);
  a06=(a06+a04);
  a27=(a15*a27);
  a06=(a06+a27);
  a19=(a19+a06);
  a00=(a00-a19);
  a01=(a33*a01);
  a18=(a35*a18);
  a01=(a01-a18);
  a01=(a01/a32);
  a01=(a01*a28);
  a00=(a00+a01);
  a30=(a21-a30);
  a30=casadi_sq(a30);
  a30=(a08*a30);
  a30=(a30+a22);
  a00=(a00/a30);
  res[0][1]=a00;
  a34=(a34/a32);
  a34=(a34*a17);
  a14=(a14-a16);
  a02=(a02*a14);
  a16=casadi_sq(a02);
  a03=(a03*a16);
  a03=(a03+a04);
  a15=(a15*a14);
  a03=(a03+a15);
  a34=(a34-a03);
  a09=(a09-a20);
  a09=(a09/a32);
  a09=(a09*a25);
  a34=(a34+a09);
  a35=(a35*a29);
  a33=(a33*a23);
  a35=(a35-a33);
  a35=(a35/a32);
  a35=(a35*a28);
  a34=(a34+a35);
  a21=(a21-a02);
  a21=casadi_sq(a21);
  a08=(a08*a21);
  a08=(a08+a22);
  a34=(a34/a08);
  res[0][2]=a34;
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
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144;
  a000=arg[2][3];
  a001=PMPM_R(1.0000000000000001e-01);
  a002=PMPM_R(6.1232339957367663e-18);
  a003=arg[0][1];
  a004=pmpm_cos(a003);
  a005=arg[0][0];
  a006=pmpm_sin(a005);
  a007=(a004*a006);
  a008=(a001*a007);
  a009=pmpm_sin(a003);
  a010=(a002*a009);
  a008=(a008-a010);
  a010=(a002*a008);
  a011=PMPM_R(3.3000000000000002e-01);
  a012=arg[0][2];
  a013=pmpm_cos(a012);
  a014=(a013*a006);
  a015=(a014*a009);
  a016=pmpm_cos(a005);
  a012=pmpm_sin(a012);
  a017=(a016*a012);
  a015=(a015-a017);
  a018=(a001*a015);
  a019=(a004*a013);
  a020=(a002*a019);
  a018=(a018+a020);
  a020=(a011*a018);
  a010=(a010+a020);
  a020=(a008+a011);
  a021=casadi_sq(a020);
  a022=(a013*a016);
  a023=(a012*a006);
  a024=(a023*a009);
  a024=(a022+a024);
  a025=(a001*a024);
  a026=(a004*a012);
  a027=(a002*a026);
  a025=(a025+a027);
  a027=-PMPM_R(1.0000000000000001e-01);
  a028=(a025+a027);
  a029=casadi_sq(a028);
  a021=(a021+a029);
  a029=-PMPM_R(6.1232339957367663e-18);
  a030=(a018+a029);
  a031=casadi_sq(a030);
  a021=(a021+a031);
  a031=pmpm_sqrt(a021);
  a032=(a010/a031);
  a033=(a032*a013);
  a008=(a027*a008);
  a034=-PMPM_R(3.3000000000000002e-01);
  a035=(a034*a025);
  a008=(a008+a035);
  a035=(a008/a031);
  a036=(a035*a012);
  a033=(a033-a036);
  a036=casadi_sq(a033);
  a036=(a001*a036);
  a037=PMPM_R(2.9999999999999999e-02);
  a038=casadi_sq(a016);
  a038=(a037*a038);
  a036=(a036+a038);
  a038=-PMPM_R(5.0000000000000017e-02);
  a039=(a038*a015);
  a040=-PMPM_R(8.6602540378443865e-02);
  a041=(a040*a019);
  a039=(a039+a041);
  a041=(a011*a039);
  a042=(a038*a007);
  a043=(a040*a009);
  a042=(a042-a043);
  a043=(a040*a042);
  a041=(a041+a043);
  a043=(a038*a024);
  a044=(a040*a026);
  a043=(a043+a044);
  a044=PMPM_R(5.0000000000000017e-02);
  a045=(a043+a044);
  a046=casadi_sq(a045);
  a047=PMPM_R(8.6602540378443865e-02);
  a048=(a039+a047);
  a049=casadi_sq(a048);
  a046=(a046+a049);
  a049=(a042+a011);
  a050=casadi_sq(a049);
  a046=(a046+a050);
  a050=pmpm_sqrt(a046);
  a051=(a041/a050);
  a052=(a051*a013);
  a042=(a044*a042);
  a053=(a034*a043);
  a042=(a042+a053);
  a053=(a042/a050);
  a054=(a053*a012);
  a052=(a052-a054);
  a054=casadi_sq(a052);
  a054=(a001*a054);
  a036=(a036+a054);
  a054=PMPM_R(8.6602540378443837e-02);
  a055=-PMPM_R(5.0000000000000044e-02);
  a007=(a055*a007);
  a056=(a054*a009);
  a007=(a007-a056);
  a056=(a054*a007);
  a015=(a055*a015);
  a057=(a054*a019);
  a015=(a015+a057);
  a057=(a011*a015);
  a056=(a056+a057);
  a024=(a055*a024);
  a057=(a054*a026);
  a024=(a024+a057);
  a057=PMPM_R(5.0000000000000044e-02);
  a058=(a024+a057);
  a059=casadi_sq(a058);
  a060=(a007+a011);
  a061=casadi_sq(a060);
  a059=(a059+a061);
  a061=-PMPM_R(8.6602540378443837e-02);
  a062=(a015+a061);
  a063=casadi_sq(a062);
  a059=(a059+a063);
  a063=pmpm_sqrt(a059);
  a064=(a056/a063);
  a065=(a064*a013);
  a007=(a057*a007);
  a034=(a034*a024);
  a007=(a007+a034);
  a034=(a007/a063);
  a066=(a034*a012);
  a065=(a065-a066);
  a066=casadi_sq(a065);
  a066=(a001*a066);
  a036=(a036+a066);
  a066=PMPM_R(2.0000000000000000e-02);
  a067=casadi_sq(a006);
  a066=(a066*a067);
  a036=(a036+a066);
  a066=(a035*a019);
  a067=(a032*a026);
  a066=(a066+a067);
  a067=(a001*a018);
  a029=(a029*a025);
  a067=(a067+a029);
  a029=(a067/a031);
  a068=(a029*a009);
  a066=(a066-a068);
  a068=casadi_sq(a066);
  a068=(a001*a068);
  a068=(a068+a037);
  a037=(a053*a019);
  a069=(a051*a026);
  a037=(a037+a069);
  a069=(a047*a043);
  a070=(a038*a039);
  a069=(a069+a070);
  a070=(a069/a050);
  a071=(a070*a009);
  a037=(a037-a071);
  a071=casadi_sq(a037);
  a071=(a001*a071);
  a068=(a068+a071);
  a071=(a034*a019);
  a072=(a064*a026);
  a071=(a071+a072);
  a061=(a061*a024);
  a072=(a055*a015);
  a061=(a061+a072);
  a072=(a061/a063);
  a073=(a072*a009);
  a071=(a071-a073);
  a073=casadi_sq(a071);
  a073=(a001*a073);
  a068=(a068+a073);
  a073=(a068*a036);
  a074=(a001*a066);
  a075=(a033*a074);
  a076=(a001*a037);
  a077=(a052*a076);
  a075=(a075+a077);
  a077=(a001*a071);
  a078=(a065*a077);
  a075=(a075+a078);
  a078=casadi_sq(a075);
  a073=(a073-a078);
  a078=(a036/a073);
  a079=arg[1][0];
  a080=arg[4][0];
  a081=(a079-a080);
  a082=arg[3][0];
  a005=(a005-a082);
  a082=arg[7][0];
  a005=(a005*a082);
  a005=(a081+a005);
  a083=(a078*a005);
  a084=(a075/a073);
  a085=arg[1][1];
  a086=arg[4][1];
  a087=(a085-a086);
  a088=arg[3][1];
  a003=(a003-a088);
  a088=arg[7][1];
  a003=(a003*a088);
  a003=(a087+a003);
  a089=(a084*a003);
  a083=(a083-a089);
  a089=arg[7][21];
  a090=(a083/a089);
  a091=PMPM_R(2.5000000000000000e-01);
  a092=PMPM_R(9.4999999999999996e-01);
  a093=(a019*a079);
  a094=(a012*a085);
  a095=(a093-a094);
  a096=(a095*a019);
  a097=casadi_sq(a096);
  a098=PMPM_R(9.9999999999999995e-07);
  a097=(a097+a098);
  a097=pmpm_sqrt(a097);
  a099=(a092*a097);
  a100=PMPM_R(1.2012005999998500e+01);
  a101=arg[7][26];
  a100=(a100+a101);
  a099=(a099+a100);
  a100=(a026*a079);
  a101=(a013*a085);
  a102=(a100+a101);
  a103=(a102*a026);
  a104=casadi_sq(a103);
  a104=(a104+a098);
  a104=pmpm_sqrt(a104);
  a105=(a092*a104);
  a099=(a099+a105);
  a105=arg[1][2];
  a106=(a009*a079);
  a107=(a105-a106);
  a107=(a107*a009);
  a108=casadi_sq(a107);
  a108=(a108+a098);
  a108=pmpm_sqrt(a108);
  a109=(a092*a108);
  a099=(a099+a109);
  a109=casadi_sq(a099);
  a109=(a091*a109);
  a110=(a090*a109);
  a000=(a000-a110);
  a081=(a081*a082);
  a110=arg[5][0];
  a081=(a081-a110);
  a111=(a068*a081);
  a000=(a000-a111);
  a087=(a087*a088);
  a111=arg[5][1];
  a087=(a087-a111);
  a112=(a075*a087);
  a000=(a000-a112);
  a112=arg[7][2];
  a113=(a005*a112);
  a114=(a068*a113);
  a000=(a000-a114);
  a114=arg[7][3];
  a115=(a003*a114);
  a116=(a075*a115);
  a000=(a000-a116);
  a116=arg[2][0];
  a117=(a096*a116);
  a000=(a000+a117);
  a117=arg[2][1];
  a118=(a103*a117);
  a000=(a000+a118);
  a118=arg[2][2];
  a119=(a107*a118);
  a000=(a000-a119);
  res[0][0]=a000;
  a000=arg[2][4];
  a119=(a068/a073);
  a120=(a119*a003);
  a121=(a084*a005);
  a120=(a120-a121);
  a121=arg[7][22];
  a122=(a120/a121);
  a095=(a095*a012);
  a123=casadi_sq(a095);
  a123=(a123+a098);
  a123=pmpm_sqrt(a123);
  a124=(a092*a123);
  a125=PMPM_R(1.2012955999998500e+01);
  a126=arg[7][27];
  a125=(a125+a126);
  a124=(a124+a125);
  a102=(a102*a013);
  a125=casadi_sq(a102);
  a125=(a125+a098);
  a125=pmpm_sqrt(a125);
  a098=(a092*a125);
  a124=(a124+a098);
  a098=casadi_sq(a124);
  a091=(a091*a098);
  a098=(a122*a091);
  a000=(a000-a098);
  a098=(a075*a081);
  a000=(a000-a098);
  a098=(a036*a087);
  a000=(a000-a098);
  a098=(a075*a113);
  a000=(a000-a098);
  a098=(a036*a115);
  a000=(a000-a098);
  a098=(a095*a116);
  a000=(a000-a098);
  a098=(a102*a117);
  a000=(a000+a098);
  res[0][1]=a000;
  a000=PMPM_R(150.);
  res[0][2]=a000;
  a000=PMPM_R(2.0000000000000001e-01);
  a098=(a000*a033);
  a126=(a004*a016);
  a127=(a001*a126);
  a128=(a127/a031);
  a129=(a002*a128);
  a030=(a030/a031);
  a022=(a022*a009);
  a023=(a023+a022);
  a022=(a001*a023);
  a130=(a030*a022);
  a028=(a028/a031);
  a017=(a017*a009);
  a017=(a017-a014);
  a014=(a001*a017);
  a131=(a028*a014);
  a130=(a130+a131);
  a020=(a020/a031);
  a127=(a020*a127);
  a130=(a130+a127);
  a130=(a130/a021);
  a127=(a130*a010);
  a129=(a129-a127);
  a127=(a011/a031);
  a131=(a127*a022);
  a129=(a129+a131);
  a131=(a129*a013);
  a027=(a027*a128);
  a128=(a130*a008);
  a027=(a027-a128);
  a128=(a127*a014);
  a027=(a027-a128);
  a128=(a027*a012);
  a131=(a131-a128);
  a128=(a098*a131);
  a132=(a000*a052);
  a133=(a038*a126);
  a134=(a133/a050);
  a135=(a040*a134);
  a048=(a048/a050);
  a136=(a038*a023);
  a137=(a048*a136);
  a045=(a045/a050);
  a138=(a038*a017);
  a139=(a045*a138);
  a137=(a137+a139);
  a049=(a049/a050);
  a133=(a049*a133);
  a137=(a137+a133);
  a137=(a137/a046);
  a133=(a137*a041);
  a135=(a135-a133);
  a133=(a011/a050);
  a139=(a133*a136);
  a135=(a135+a139);
  a139=(a135*a013);
  a134=(a044*a134);
  a140=(a137*a042);
  a134=(a134-a140);
  a140=(a133*a138);
  a134=(a134-a140);
  a140=(a134*a012);
  a139=(a139-a140);
  a140=(a132*a139);
  a128=(a128+a140);
  a140=(a000*a065);
  a126=(a055*a126);
  a141=(a126/a063);
  a142=(a054*a141);
  a062=(a062/a063);
  a023=(a055*a023);
  a143=(a062*a023);
  a058=(a058/a063);
  a017=(a055*a017);
  a144=(a058*a017);
  a143=(a143+a144);
  a060=(a060/a063);
  a126=(a060*a126);
  a143=(a143+a126);
  a143=(a143/a059);
  a126=(a143*a056);
  a142=(a142-a126);
  a011=(a011/a063);
  a126=(a011*a023);
  a142=(a142+a126);
  a126=(a142*a013);
  a141=(a057*a141);
  a144=(a143*a007);
  a141=(a141-a144);
  a144=(a011*a017);
  a141=(a141-a144);
  a144=(a141*a012);
  a126=(a126-a144);
  a144=(a140*a126);
  a128=(a128+a144);
  a144=PMPM_R(5.9999999999999998e-02);
  a144=(a144*a016);
  a144=(a144*a006);
  a128=(a128-a144);
  a144=PMPM_R(4.0000000000000001e-02);
  a144=(a144*a006);
  a144=(a144*a016);
  a128=(a128+a144);
  a144=(a128/a073);
  a016=(a128*a068);
  a066=(a000*a066);
  a027=(a027*a019);
  a129=(a129*a026);
  a027=(a027+a129);
  a129=(a001/a031);
  a022=(a129*a022);
  a130=(a130*a067);
  a022=(a022-a130);
  a031=(a002/a031);
  a014=(a031*a014);
  a022=(a022-a014);
  a022=(a022*a009);
  a027=(a027-a022);
  a022=(a066*a027);
  a037=(a000*a037);
  a134=(a134*a019);
  a135=(a135*a026);
  a134=(a134+a135);
  a047=(a047/a050);
  a138=(a047*a138);
  a137=(a137*a069);
  a138=(a138-a137);
  a044=(a044/a050);
  a136=(a044*a136);
  a138=(a138-a136);
  a138=(a138*a009);
  a134=(a134-a138);
  a138=(a037*a134);
  a022=(a022+a138);
  a000=(a000*a071);
  a141=(a141*a019);
  a142=(a142*a026);
  a141=(a141+a142);
  a143=(a143*a061);
  a142=(a054/a063);
  a017=(a142*a017);
  a143=(a143+a017);
  a057=(a057/a063);
  a023=(a057*a023);
  a143=(a143+a023);
  a143=(a143*a009);
  a141=(a141+a143);
  a143=(a000*a141);
  a022=(a022+a143);
  a143=(a022*a036);
  a016=(a016+a143);
  a143=(PMPM_R(2.)*a075);
  a052=(a001*a052);
  a134=(a052*a134);
  a065=(a001*a065);
  a141=(a065*a141);
  a134=(a134+a141);
  a131=(a074*a131);
  a134=(a134+a131);
  a139=(a076*a139);
  a134=(a134+a139);
  a126=(a077*a126);
  a134=(a134+a126);
  a033=(a001*a033);
  a027=(a033*a027);
  a134=(a134+a027);
  a027=(a143*a134);
  a016=(a016-a027);
  a027=casadi_sq(a073);
  a016=(a016/a027);
  a126=(a016*a036);
  a144=(a144-a126);
  a144=(a144*a005);
  a126=(a078*a082);
  a144=(a144+a126);
  a126=(a016*a075);
  a139=(a134/a073);
  a126=(a126-a139);
  a139=(a126*a003);
  a144=(a144+a139);
  a109=(a109/a089);
  a144=(a144*a109);
  a113=(a113+a081);
  a081=(a022*a113);
  a144=(a144+a081);
  a115=(a115+a087);
  a087=(a134*a115);
  a144=(a144+a087);
  a087=(a068*a082);
  a081=(a087*a112);
  a144=(a144+a081);
  a144=(-a144);
  res[1][0]=a144;
  a126=(a126*a005);
  a144=(a084*a082);
  a126=(a126-a144);
  a022=(a022/a073);
  a016=(a016*a068);
  a022=(a022-a016);
  a022=(a022*a003);
  a126=(a126+a022);
  a091=(a091/a121);
  a126=(a126*a091);
  a134=(a134*a113);
  a126=(a126+a134);
  a128=(a128*a115);
  a126=(a126+a128);
  a128=(a075*a082);
  a134=(a128*a112);
  a126=(a126+a134);
  a126=(-a126);
  res[1][1]=a126;
  a126=PMPM_R(0.);
  res[1][2]=a126;
  a134=-PMPM_R(2.);
  a121=(a134*a093);
  a121=(a094+a121);
  a022=(a013*a009);
  a016=(a121*a022);
  a144=(a016*a116);
  a081=(a019*a006);
  a089=(a001*a081);
  a139=(a002*a022);
  a089=(a089-a139);
  a139=(a127*a089);
  a131=(a030*a089);
  a141=(a026*a006);
  a023=(a001*a141);
  a063=(a012*a009);
  a017=(a002*a063);
  a023=(a023-a017);
  a017=(a028*a023);
  a131=(a131+a017);
  a006=(a009*a006);
  a001=(a001*a006);
  a002=(a002*a004);
  a001=(a001+a002);
  a020=(a020*a001);
  a131=(a131-a020);
  a131=(a131/a021);
  a020=(a131*a010);
  a139=(a139-a020);
  a020=(a031*a001);
  a139=(a139-a020);
  a020=(a139*a013);
  a001=(a129*a001);
  a002=(a131*a008);
  a017=(a127*a023);
  a002=(a002+a017);
  a001=(a001-a002);
  a002=(a001*a012);
  a020=(a020-a002);
  a002=(a098*a020);
  a017=(a038*a081);
  a071=(a040*a022);
  a017=(a017-a071);
  a071=(a048*a017);
  a138=(a038*a141);
  a136=(a040*a063);
  a138=(a138-a136);
  a136=(a045*a138);
  a071=(a071+a136);
  a038=(a038*a006);
  a040=(a040*a004);
  a038=(a038+a040);
  a049=(a049*a038);
  a071=(a071-a049);
  a071=(a071/a046);
  a049=(a071*a042);
  a040=(a044*a038);
  a049=(a049+a040);
  a040=(a133*a138);
  a049=(a049+a040);
  a040=(a049*a012);
  a136=(a133*a017);
  a050=(a071*a041);
  a136=(a136-a050);
  a038=(a047*a038);
  a136=(a136+a038);
  a038=(a136*a013);
  a040=(a040+a038);
  a038=(a132*a040);
  a002=(a002+a038);
  a081=(a055*a081);
  a038=(a054*a022);
  a081=(a081-a038);
  a038=(a062*a081);
  a141=(a055*a141);
  a050=(a054*a063);
  a141=(a141-a050);
  a050=(a058*a141);
  a038=(a038+a050);
  a054=(a054*a004);
  a055=(a055*a006);
  a054=(a054+a055);
  a060=(a060*a054);
  a038=(a038-a060);
  a038=(a038/a059);
  a060=(a038*a007);
  a055=(a057*a054);
  a060=(a060+a055);
  a055=(a011*a141);
  a060=(a060+a055);
  a055=(a060*a012);
  a006=(a011*a081);
  a050=(a038*a056);
  a006=(a006-a050);
  a054=(a142*a054);
  a006=(a006-a054);
  a054=(a006*a013);
  a055=(a055+a054);
  a054=(a140*a055);
  a002=(a002+a054);
  a054=(a002/a073);
  a050=(a002*a068);
  a001=(a001*a019);
  a139=(a139*a026);
  a001=(a001+a139);
  a089=(a129*a089);
  a131=(a131*a067);
  a089=(a089-a131);
  a023=(a031*a023);
  a089=(a089-a023);
  a089=(a089*a009);
  a001=(a001-a089);
  a089=(a035*a022);
  a001=(a001-a089);
  a089=(a032*a063);
  a001=(a001-a089);
  a029=(a029*a004);
  a001=(a001-a029);
  a029=(a066*a001);
  a136=(a136*a026);
  a049=(a049*a019);
  a136=(a136-a049);
  a138=(a047*a138);
  a071=(a071*a069);
  a138=(a138-a071);
  a017=(a044*a017);
  a138=(a138-a017);
  a138=(a138*a009);
  a136=(a136-a138);
  a138=(a053*a022);
  a136=(a136-a138);
  a138=(a051*a063);
  a136=(a136-a138);
  a070=(a070*a004);
  a136=(a136-a070);
  a070=(a037*a136);
  a029=(a029+a070);
  a006=(a006*a026);
  a060=(a060*a019);
  a006=(a006-a060);
  a038=(a038*a061);
  a141=(a142*a141);
  a038=(a038+a141);
  a081=(a057*a081);
  a038=(a038+a081);
  a038=(a038*a009);
  a006=(a006+a038);
  a038=(a034*a022);
  a006=(a006-a038);
  a038=(a064*a063);
  a006=(a006-a038);
  a072=(a072*a004);
  a006=(a006-a072);
  a072=(a000*a006);
  a029=(a029+a072);
  a072=(a029*a036);
  a050=(a050+a072);
  a136=(a052*a136);
  a006=(a065*a006);
  a136=(a136+a006);
  a020=(a074*a020);
  a136=(a136+a020);
  a040=(a076*a040);
  a136=(a136+a040);
  a055=(a077*a055);
  a136=(a136+a055);
  a001=(a033*a001);
  a136=(a136+a001);
  a001=(a143*a136);
  a050=(a050-a001);
  a050=(a050/a027);
  a001=(a050*a036);
  a054=(a054-a001);
  a054=(a054*a005);
  a001=(a084*a088);
  a054=(a054-a001);
  a001=(a050*a075);
  a055=(a136/a073);
  a001=(a001-a055);
  a055=(a001*a003);
  a054=(a054+a055);
  a054=(a054*a109);
  a055=PMPM_R(5.0000000000000000e-01);
  a090=(a055*a090);
  a090=(a090*a099);
  a099=(a092*a096);
  a099=(a099/a097);
  a016=(a099*a016);
  a097=(a092*a103);
  a097=(a097/a104);
  a104=(a134*a100);
  a104=(a104-a101);
  a040=(a104*a063);
  a020=(a097*a040);
  a016=(a016+a020);
  a020=(a092*a107);
  a020=(a020/a108);
  a106=(a134*a106);
  a106=(a106+a105);
  a106=(a106*a004);
  a004=(a020*a106);
  a016=(a016+a004);
  a016=(a090*a016);
  a054=(a054+a016);
  a016=(a029*a113);
  a054=(a054+a016);
  a016=(a136*a115);
  a054=(a054+a016);
  a144=(a144-a054);
  a040=(a040*a117);
  a144=(a144+a040);
  a106=(a106*a118);
  a144=(a144-a106);
  a106=(a075*a088);
  a040=(a106*a114);
  a144=(a144-a040);
  res[1][3]=a144;
  a055=(a055*a122);
  a055=(a055*a124);
  a124=(a092*a095);
  a124=(a124/a123);
  a123=(a012*a079);
  a022=(a123*a022);
  a122=(a124*a022);
  a092=(a092*a102);
  a092=(a092/a125);
  a079=(a013*a079);
  a063=(a079*a063);
  a125=(a092*a063);
  a122=(a122+a125);
  a122=(a055*a122);
  a001=(a001*a005);
  a125=(a119*a088);
  a001=(a001+a125);
  a029=(a029/a073);
  a050=(a050*a068);
  a029=(a029-a050);
  a029=(a029*a003);
  a001=(a001+a029);
  a001=(a001*a091);
  a122=(a122-a001);
  a136=(a136*a113);
  a122=(a122-a136);
  a002=(a002*a115);
  a122=(a122-a002);
  a022=(a022*a116);
  a122=(a122+a022);
  a063=(a063*a117);
  a122=(a122-a063);
  a063=(a036*a088);
  a022=(a063*a114);
  a122=(a122-a022);
  res[1][4]=a122;
  res[1][5]=a126;
  a122=(a019*a013);
  a122=(a122*a085);
  a121=(a121*a026);
  a122=(a122-a121);
  a121=(a099*a122);
  a104=(a104*a019);
  a022=(a026*a012);
  a022=(a022*a085);
  a104=(a104+a022);
  a022=(a097*a104);
  a121=(a121+a022);
  a121=(a090*a121);
  a028=(a028*a018);
  a030=(a030*a025);
  a028=(a028-a030);
  a028=(a028/a021);
  a008=(a028*a008);
  a021=(a127*a018);
  a008=(a008+a021);
  a021=(a008*a012);
  a010=(a028*a010);
  a127=(a127*a025);
  a010=(a010+a127);
  a127=(a010*a013);
  a021=(a021-a127);
  a127=(a035*a013);
  a021=(a021-a127);
  a127=(a032*a012);
  a021=(a021-a127);
  a098=(a098*a021);
  a045=(a045*a039);
  a048=(a048*a043);
  a045=(a045-a048);
  a045=(a045/a046);
  a042=(a045*a042);
  a046=(a133*a039);
  a042=(a042+a046);
  a046=(a042*a012);
  a041=(a045*a041);
  a133=(a133*a043);
  a041=(a041+a133);
  a133=(a041*a013);
  a046=(a046-a133);
  a133=(a053*a013);
  a046=(a046-a133);
  a133=(a051*a012);
  a046=(a046-a133);
  a132=(a132*a046);
  a098=(a098+a132);
  a058=(a058*a015);
  a062=(a062*a024);
  a058=(a058-a062);
  a058=(a058/a059);
  a007=(a058*a007);
  a059=(a011*a015);
  a007=(a007+a059);
  a059=(a007*a012);
  a056=(a058*a056);
  a011=(a011*a024);
  a056=(a056+a011);
  a011=(a056*a013);
  a059=(a059-a011);
  a011=(a034*a013);
  a059=(a059-a011);
  a011=(a064*a012);
  a059=(a059-a011);
  a140=(a140*a059);
  a098=(a098+a140);
  a140=(a098/a073);
  a011=(a098*a068);
  a028=(a028*a067);
  a129=(a129*a025);
  a028=(a028+a129);
  a031=(a031*a018);
  a028=(a028+a031);
  a028=(a028*a009);
  a008=(a008*a019);
  a010=(a010*a026);
  a008=(a008+a010);
  a028=(a028-a008);
  a035=(a035*a026);
  a028=(a028-a035);
  a032=(a032*a019);
  a028=(a028+a032);
  a066=(a066*a028);
  a051=(a051*a019);
  a042=(a042*a019);
  a041=(a041*a026);
  a042=(a042+a041);
  a047=(a047*a039);
  a045=(a045*a069);
  a047=(a047-a045);
  a044=(a044*a043);
  a047=(a047+a044);
  a047=(a047*a009);
  a042=(a042+a047);
  a053=(a053*a026);
  a042=(a042+a053);
  a051=(a051-a042);
  a037=(a037*a051);
  a066=(a066+a037);
  a064=(a064*a019);
  a007=(a007*a019);
  a056=(a056*a026);
  a007=(a007+a056);
  a057=(a057*a024);
  a058=(a058*a061);
  a142=(a142*a015);
  a058=(a058+a142);
  a057=(a057-a058);
  a057=(a057*a009);
  a007=(a007+a057);
  a034=(a034*a026);
  a007=(a007+a034);
  a064=(a064-a007);
  a000=(a000*a064);
  a066=(a066+a000);
  a000=(a066*a036);
  a011=(a011+a000);
  a052=(a052*a051);
  a065=(a065*a064);
  a052=(a052+a065);
  a074=(a074*a021);
  a052=(a052+a074);
  a076=(a076*a046);
  a052=(a052+a076);
  a077=(a077*a059);
  a052=(a052+a077);
  a033=(a033*a028);
  a052=(a052+a033);
  a143=(a143*a052);
  a011=(a011-a143);
  a011=(a011/a027);
  a027=(a011*a036);
  a140=(a140-a027);
  a140=(a140*a005);
  a027=(a011*a075);
  a143=(a052/a073);
  a027=(a027-a143);
  a143=(a027*a003);
  a140=(a140+a143);
  a140=(a140*a109);
  a121=(a121-a140);
  a140=(a066*a113);
  a121=(a121-a140);
  a140=(a052*a115);
  a121=(a121-a140);
  a122=(a122*a116);
  a121=(a121-a122);
  a104=(a104*a117);
  a121=(a121-a104);
  res[1][6]=a121;
  a101=(a134*a101);
  a101=(a101-a100);
  a101=(a101*a012);
  a079=(a079*a019);
  a101=(a101+a079);
  a079=(a101*a117);
  a027=(a027*a005);
  a066=(a066/a073);
  a011=(a011*a068);
  a066=(a066-a011);
  a066=(a066*a003);
  a027=(a027+a066);
  a027=(a027*a091);
  a134=(a134*a094);
  a093=(a093+a134);
  a093=(a093*a013);
  a123=(a123*a026);
  a093=(a093-a123);
  a123=(a124*a093);
  a101=(a092*a101);
  a123=(a123+a101);
  a123=(a055*a123);
  a027=(a027+a123);
  a052=(a052*a113);
  a027=(a027+a052);
  a098=(a098*a115);
  a027=(a027+a098);
  a093=(a093*a116);
  a027=(a027+a093);
  a079=(a079-a027);
  res[1][7]=a079;
  res[1][8]=a126;
  a079=casadi_sq(a019);
  a027=(a079*a116);
  a079=(a099*a079);
  a093=casadi_sq(a026);
  a098=(a097*a093);
  a079=(a079+a098);
  a098=casadi_sq(a009);
  a115=(a020*a098);
  a079=(a079-a115);
  a079=(a090*a079);
  a115=(a078*a109);
  a079=(a079+a115);
  a079=(a079+a087);
  a115=(a068*a112);
  a079=(a079+a115);
  a027=(a027-a079);
  a093=(a093*a117);
  a027=(a027+a093);
  a098=(a118*a098);
  a027=(a027+a098);
  res[2][0]=a027;
  a027=(a084*a091);
  a019=(a019*a012);
  a098=(a124*a019);
  a026=(a026*a013);
  a093=(a092*a026);
  a098=(a098+a093);
  a098=(a055*a098);
  a027=(a027-a098);
  a027=(a027-a128);
  a112=(a075*a112);
  a027=(a027-a112);
  a098=(a019*a116);
  a027=(a027-a098);
  a093=(a026*a117);
  a027=(a027+a093);
  res[2][1]=a027;
  res[2][2]=a126;
  a027=(a084*a109);
  a097=(a097*a026);
  a099=(a099*a019);
  a097=(a097-a099);
  a097=(a090*a097);
  a027=(a027-a097);
  a027=(a027-a106);
  a097=(a075*a114);
  a027=(a027-a097);
  a027=(a027-a098);
  a027=(a027+a093);
  res[2][3]=a027;
  a012=casadi_sq(a012);
  a116=(a116*a012);
  a013=casadi_sq(a013);
  a092=(a092*a013);
  a124=(a124*a012);
  a092=(a092-a124);
  a055=(a055*a092);
  a092=(a119*a091);
  a055=(a055+a092);
  a055=(a055+a063);
  a114=(a036*a114);
  a055=(a055+a114);
  a116=(a116-a055);
  a117=(a117*a013);
  a116=(a116+a117);
  res[2][4]=a116;
  res[2][5]=a126;
  a020=(a020*a009);
  a090=(a090*a020);
  a118=(a118*a009);
  a090=(a090+a118);
  a090=(-a090);
  res[2][6]=a090;
  res[2][7]=a126;
  res[2][8]=a126;
  res[3][0]=a096;
  a090=(-a095);
  res[3][1]=a090;
  res[3][2]=a126;
  res[3][3]=a103;
  res[3][4]=a102;
  res[3][5]=a126;
  a090=(-a107);
  res[3][6]=a090;
  res[3][7]=a126;
  res[3][8]=a126;
  a090=PMPM_R(1.);
  res[3][9]=a090;
  res[3][10]=a126;
  res[3][11]=a126;
  res[3][12]=a126;
  res[3][13]=a090;
  res[3][14]=a126;
  a090=arg[6][0];
  a068=(a068*a090);
  a088=(a088*a086);
  a088=(a088+a111);
  a086=(a084*a088);
  a082=(a082*a080);
  a082=(a082+a110);
  a078=(a078*a082);
  a086=(a086-a078);
  a086=(a086*a109);
  a068=(a068-a086);
  a086=arg[6][1];
  a109=(a075*a086);
  a068=(a068+a109);
  a087=(a087*a110);
  a068=(a068+a087);
  a106=(a106*a111);
  a068=(a068+a106);
  a115=(a115*a082);
  a068=(a068+a115);
  a097=(a097*a088);
  a068=(a068+a097);
  res[4][0]=a068;
  a075=(a075*a090);
  a084=(a084*a082);
  a119=(a119*a088);
  a084=(a084-a119);
  a084=(a084*a091);
  a075=(a075-a084);
  a036=(a036*a086);
  a075=(a075+a036);
  a128=(a128*a110);
  a075=(a075+a128);
  a063=(a063*a111);
  a075=(a075+a063);
  a112=(a112*a082);
  a075=(a075+a112);
  a114=(a114*a088);
  a075=(a075+a114);
  res[4][1]=a075;
  res[4][2]=a126;
  res[5][0]=a005;
  res[5][1]=a003;
  a003=(a120*a095);
  a005=(a083*a096);
  a003=(a003-a005);
  res[6][0]=a003;
  a003=(a083*a103);
  a005=(a120*a102);
  a003=(a003+a005);
  a003=(-a003);
  res[6][1]=a003;
  a003=(a083*a107);
  res[6][2]=a003;
  a083=(-a083);
  res[6][3]=a083;
  a120=(-a120);
  res[6][4]=a120;
  a096=(-a096);
  res[7][0]=a096;
  res[7][1]=a095;
  a103=(-a103);
  res[7][2]=a103;
  a102=(-a102);
  res[7][3]=a102;
  res[7][4]=a107;
  res[7][5]=a126;
  a107=-PMPM_R(1.);
  res[7][6]=a107;
  res[7][7]=a126;
  res[7][8]=a126;
  res[7][9]=a107;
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
  a00=(a00-a03);
  res[0][0]=a00;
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
  a03=(a03-a07);
  res[0][1]=a03;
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
  a07=(a07-a09);
  res[0][2]=a07;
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
  a09=(a09-a12);
  res[0][3]=a09;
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
  a12=(a12-a15);
  res[0][4]=a12;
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
  a10=(a10-a14);
  res[2][0]=a10;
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
  a14=(a14-a11);
  res[2][1]=a14;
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
  a11=(a11-a07);
  res[2][2]=a11;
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
  a07=(a07-a03);
  res[2][3]=a07;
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
  a03=(a03-a00);
  res[2][4]=a03;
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
  a00=(a00-a16);
  res[2][5]=a00;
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
  a16=(a16-a19);
  res[2][6]=a16;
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
  a19=(a19-a22);
  res[2][7]=a19;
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
  a22=(a22-a25);
  res[2][8]=a22;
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

/* pmpm_arc_step:(theta[3],theta_dot[3],theta_ddot[3],p[3],yd[2],yd_dot[2],yd_ddot[2],yd_dddot[2],beta_p[5],beta_tau[9],q_prev[3],adapt,design[35])->(u_in[3],u_out[3],beta_p_next[5],beta_tau_next[9],q_md[3],q_applied[3],z1[2],z2[2],z3[3],tau_d[3],x3[3],tau_dot_dc[3],tau_ds2[2],q_mds2[3]) */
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
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135;
  a000=PMPM_R(1.);
  a001=PMPM_R(0.);
  a002=-PMPM_R(5.0000000000000000e-01);
  a003=PMPM_R(1.0000000000000001e-01);
  a004=PMPM_R(6.1232339957367663e-18);
  a005=arg[0][1];
  a006=pmpm_cos(a005);
  a007=arg[0][0];
  a008=pmpm_sin(a007);
  a009=(a006*a008);
  a010=(a003*a009);
  a011=pmpm_sin(a005);
  a012=(a004*a011);
  a010=(a010-a012);
  a012=(a004*a010);
  a013=PMPM_R(3.3000000000000002e-01);
  a014=arg[0][2];
  a015=pmpm_cos(a014);
  a016=(a015*a008);
  a017=(a016*a011);
  a018=pmpm_cos(a007);
  a014=pmpm_sin(a014);
  a019=(a018*a014);
  a017=(a017-a019);
  a020=(a003*a017);
  a021=(a006*a015);
  a022=(a004*a021);
  a020=(a020+a022);
  a022=(a013*a020);
  a012=(a012+a022);
  a022=(a010+a013);
  a023=casadi_sq(a022);
  a024=(a015*a018);
  a025=(a014*a008);
  a026=(a025*a011);
  a026=(a024+a026);
  a027=(a003*a026);
  a028=(a006*a014);
  a029=(a004*a028);
  a027=(a027+a029);
  a029=-PMPM_R(1.0000000000000001e-01);
  a030=(a027+a029);
  a031=casadi_sq(a030);
  a023=(a023+a031);
  a031=-PMPM_R(6.1232339957367663e-18);
  a032=(a020+a031);
  a033=casadi_sq(a032);
  a023=(a023+a033);
  a033=pmpm_sqrt(a023);
  a034=(a012/a033);
  a035=(a034*a015);
  a010=(a029*a010);
  a036=-PMPM_R(3.3000000000000002e-01);
  a037=(a036*a027);
  a010=(a010+a037);
  a037=(a010/a033);
  a038=(a037*a014);
  a035=(a035-a038);
  a038=casadi_sq(a035);
  a039=(a003*a038);
  a040=PMPM_R(2.9999999999999999e-02);
  a041=casadi_sq(a018);
  a041=(a040*a041);
  a039=(a039+a041);
  a041=-PMPM_R(5.0000000000000017e-02);
  a042=(a041*a017);
  a043=-PMPM_R(8.6602540378443865e-02);
  a044=(a043*a021);
  a042=(a042+a044);
  a044=(a013*a042);
  a045=(a041*a009);
  a046=(a043*a011);
  a045=(a045-a046);
  a046=(a043*a045);
  a044=(a044+a046);
  a046=(a041*a026);
  a047=(a043*a028);
  a046=(a046+a047);
  a047=PMPM_R(5.0000000000000017e-02);
  a048=(a046+a047);
  a049=casadi_sq(a048);
  a050=PMPM_R(8.6602540378443865e-02);
  a051=(a042+a050);
  a052=casadi_sq(a051);
  a049=(a049+a052);
  a052=(a045+a013);
  a053=casadi_sq(a052);
  a049=(a049+a053);
  a053=pmpm_sqrt(a049);
  a054=(a044/a053);
  a055=(a054*a015);
  a045=(a047*a045);
  a056=(a036*a046);
  a045=(a045+a056);
  a056=(a045/a053);
  a057=(a056*a014);
  a055=(a055-a057);
  a057=casadi_sq(a055);
  a058=(a003*a057);
  a039=(a039+a058);
  a058=PMPM_R(8.6602540378443837e-02);
  a059=-PMPM_R(5.0000000000000044e-02);
  a009=(a059*a009);
  a060=(a058*a011);
  a009=(a009-a060);
  a060=(a058*a009);
  a061=(a059*a017);
  a062=(a058*a021);
  a061=(a061+a062);
  a062=(a013*a061);
  a060=(a060+a062);
  a062=(a059*a026);
  a063=(a058*a028);
  a062=(a062+a063);
  a063=PMPM_R(5.0000000000000044e-02);
  a064=(a062+a063);
  a065=casadi_sq(a064);
  a066=(a009+a013);
  a067=casadi_sq(a066);
  a065=(a065+a067);
  a067=-PMPM_R(8.6602540378443837e-02);
  a068=(a061+a067);
  a069=casadi_sq(a068);
  a065=(a065+a069);
  a069=pmpm_sqrt(a065);
  a070=(a060/a069);
  a071=(a070*a015);
  a009=(a063*a009);
  a036=(a036*a062);
  a009=(a009+a036);
  a036=(a009/a069);
  a072=(a036*a014);
  a071=(a071-a072);
  a072=casadi_sq(a071);
  a073=(a003*a072);
  a039=(a039+a073);
  a073=PMPM_R(2.0000000000000000e-02);
  a074=casadi_sq(a008);
  a073=(a073*a074);
  a039=(a039+a073);
  a073=(a037*a021);
  a074=(a034*a028);
  a073=(a073+a074);
  a020=(a003*a020);
  a027=(a031*a027);
  a020=(a020+a027);
  a027=(a020/a033);
  a074=(a027*a011);
  a073=(a073-a074);
  a074=casadi_sq(a073);
  a075=(a003*a074);
  a075=(a075+a040);
  a040=(a056*a021);
  a076=(a054*a028);
  a040=(a040+a076);
  a046=(a050*a046);
  a042=(a041*a042);
  a046=(a046+a042);
  a042=(a046/a053);
  a076=(a042*a011);
  a040=(a040-a076);
  a076=casadi_sq(a040);
  a077=(a003*a076);
  a075=(a075+a077);
  a077=(a036*a021);
  a078=(a070*a028);
  a077=(a077+a078);
  a062=(a067*a062);
  a061=(a059*a061);
  a062=(a062+a061);
  a061=(a062/a069);
  a078=(a061*a011);
  a077=(a077-a078);
  a078=casadi_sq(a077);
  a079=(a003*a078);
  a075=(a075+a079);
  a079=(a075*a039);
  a080=(a003*a073);
  a081=(a035*a080);
  a082=(a003*a040);
  a083=(a055*a082);
  a081=(a081+a083);
  a083=(a003*a077);
  a084=(a071*a083);
  a081=(a081+a084);
  a084=casadi_sq(a081);
  a079=(a079-a084);
  a084=(a039/a079);
  a085=arg[1][0];
  a086=arg[5][0];
  a086=(a085-a086);
  a087=arg[4][0];
  a007=(a007-a087);
  a087=arg[12][0];
  a088=(a007*a087);
  a088=(a086+a088);
  a089=(a084*a088);
  a090=(a081/a079);
  a091=arg[1][1];
  a092=arg[5][1];
  a092=(a091-a092);
  a093=arg[4][1];
  a005=(a005-a093);
  a093=arg[12][1];
  a094=(a005*a093);
  a094=(a092+a094);
  a095=(a090*a094);
  a089=(a089-a095);
  a095=arg[12][21];
  a096=(a089/a095);
  a097=(a002*a096);
  a098=PMPM_R(9.4999999999999996e-01);
  a099=(a021*a085);
  a100=(a014*a091);
  a101=(a099-a100);
  a102=(a101*a021);
  a103=casadi_sq(a102);
  a104=PMPM_R(9.9999999999999995e-07);
  a103=(a103+a104);
  a103=pmpm_sqrt(a103);
  a105=(a098*a103);
  a106=PMPM_R(1.2012005999998500e+01);
  a107=arg[12][26];
  a106=(a106+a107);
  a105=(a105+a106);
  a106=(a028*a085);
  a107=(a015*a091);
  a108=(a106+a107);
  a109=(a108*a028);
  a110=casadi_sq(a109);
  a110=(a110+a104);
  a110=pmpm_sqrt(a110);
  a111=(a098*a110);
  a105=(a105+a111);
  a111=arg[1][2];
  a112=(a011*a085);
  a113=(a111-a112);
  a113=(a113*a011);
  a114=casadi_sq(a113);
  a114=(a114+a104);
  a114=pmpm_sqrt(a114);
  a115=(a098*a114);
  a105=(a105+a115);
  a097=(a097*a105);
  a115=(a006*a091);
  a116=-PMPM_R(2.);
  a112=(a116*a112);
  a112=(a112+a111);
  a112=(a115*a112);
  a117=arg[2][2];
  a117=(a011*a117);
  a112=(a112+a117);
  a117=arg[2][0];
  a118=casadi_sq(a011);
  a118=(a117*a118);
  a112=(a112-a118);
  a118=(a098*a113);
  a118=(a112*a118);
  a118=(a118/a114);
  a114=(a021*a014);
  a119=arg[2][1];
  a120=(a114*a119);
  a121=(a011*a091);
  a122=(a121*a015);
  a123=(a028*a111);
  a122=(a122+a123);
  a123=(a116*a099);
  a123=(a100+a123);
  a123=(a122*a123);
  a120=(a120-a123);
  a123=casadi_sq(a021);
  a123=(a123*a117);
  a120=(a120-a123);
  a123=(a015*a111);
  a124=(a021*a123);
  a124=(a124*a091);
  a120=(a120+a124);
  a124=(a098*a102);
  a124=(a120*a124);
  a124=(a124/a103);
  a103=(a021*a111);
  a125=(a121*a014);
  a103=(a103-a125);
  a125=(a116*a106);
  a125=(a125-a107);
  a125=(a103*a125);
  a126=(a028*a015);
  a127=(a126*a119);
  a125=(a125-a127);
  a127=casadi_sq(a028);
  a127=(a127*a117);
  a125=(a125-a127);
  a127=(a014*a111);
  a128=(a028*a127);
  a128=(a128*a091);
  a125=(a125+a128);
  a128=(a098*a109);
  a128=(a125*a128);
  a128=(a128/a110);
  a124=(a124+a128);
  a118=(a118-a124);
  a097=(a097*a118);
  a118=arg[6][0];
  a124=(a117-a118);
  a086=(a086*a087);
  a128=(a124+a086);
  a084=(a084*a128);
  a110=arg[6][1];
  a129=(a119-a110);
  a092=(a092*a093);
  a130=(a129+a092);
  a131=(a090*a130);
  a084=(a084-a131);
  a131=(a018*a085);
  a006=(a131*a006);
  a121=(a121*a008);
  a006=(a006-a121);
  a121=(a003*a006);
  a132=(a004*a115);
  a121=(a121-a132);
  a132=(a121/a033);
  a133=(a004*a132);
  a030=(a030/a033);
  a017=(a017*a111);
  a134=(a008*a091);
  a135=(a134*a028);
  a017=(a017+a135);
  a019=(a019*a011);
  a019=(a019-a016);
  a019=(a019*a085);
  a017=(a017+a019);
  a019=(a003*a017);
  a016=(a004*a103);
  a019=(a019+a016);
  a030=(a030*a019);
  a022=(a022/a033);
  a022=(a022*a121);
  a030=(a030+a022);
  a032=(a032/a033);
  a134=(a021*a134);
  a024=(a024*a011);
  a025=(a025+a024);
  a025=(a025*a085);
  a134=(a134+a025);
  a026=(a026*a111);
  a134=(a134-a026);
  a026=(a003*a134);
  a004=(a004*a122);
  a026=(a026-a004);
  a032=(a032*a026);
  a030=(a030+a032);
  a030=(a030/a023);
  a012=(a030*a012);
  a133=(a133-a012);
  a012=(a013/a033);
  a023=(a012*a026);
  a133=(a133+a023);
  a023=(a133*a015);
  a029=(a029*a132);
  a010=(a030*a010);
  a029=(a029-a010);
  a012=(a012*a019);
  a029=(a029-a012);
  a012=(a029*a014);
  a023=(a023-a012);
  a012=(a037*a123);
  a023=(a023-a012);
  a012=(a034*a127);
  a023=(a023-a012);
  a012=PMPM_R(2.0000000000000001e-01);
  a010=(a012*a035);
  a010=(a023*a010);
  a132=PMPM_R(5.9999999999999998e-02);
  a132=(a132*a018);
  a018=(a008*a085);
  a132=(a132*a018);
  a010=(a010-a132);
  a132=(a041*a006);
  a018=(a043*a115);
  a132=(a132-a018);
  a018=(a132/a053);
  a032=(a043*a018);
  a048=(a048/a053);
  a004=(a041*a017);
  a025=(a043*a103);
  a004=(a004+a025);
  a048=(a048*a004);
  a051=(a051/a053);
  a025=(a041*a134);
  a043=(a043*a122);
  a025=(a025-a043);
  a051=(a051*a025);
  a048=(a048+a051);
  a052=(a052/a053);
  a052=(a052*a132);
  a048=(a048+a052);
  a048=(a048/a049);
  a044=(a048*a044);
  a032=(a032-a044);
  a044=(a013/a053);
  a049=(a044*a025);
  a032=(a032+a049);
  a049=(a032*a015);
  a047=(a047*a018);
  a045=(a048*a045);
  a047=(a047-a045);
  a044=(a044*a004);
  a047=(a047-a044);
  a044=(a047*a014);
  a049=(a049-a044);
  a044=(a056*a123);
  a049=(a049-a044);
  a044=(a054*a127);
  a049=(a049-a044);
  a044=(a012*a055);
  a044=(a049*a044);
  a010=(a010+a044);
  a006=(a059*a006);
  a044=(a058*a115);
  a006=(a006-a044);
  a044=(a006/a069);
  a045=(a058*a044);
  a064=(a064/a069);
  a017=(a059*a017);
  a018=(a058*a103);
  a017=(a017+a018);
  a064=(a064*a017);
  a066=(a066/a069);
  a066=(a066*a006);
  a064=(a064+a066);
  a068=(a068/a069);
  a134=(a059*a134);
  a058=(a058*a122);
  a134=(a134-a058);
  a068=(a068*a134);
  a064=(a064+a068);
  a064=(a064/a065);
  a060=(a064*a060);
  a045=(a045-a060);
  a013=(a013/a069);
  a060=(a013*a134);
  a045=(a045+a060);
  a060=(a045*a015);
  a063=(a063*a044);
  a009=(a064*a009);
  a063=(a063-a009);
  a013=(a013*a017);
  a063=(a063-a013);
  a013=(a063*a014);
  a060=(a060-a013);
  a013=(a036*a123);
  a060=(a060-a013);
  a013=(a070*a127);
  a060=(a060-a013);
  a013=(a012*a071);
  a013=(a060*a013);
  a010=(a010+a013);
  a013=PMPM_R(4.0000000000000001e-02);
  a013=(a013*a008);
  a013=(a013*a131);
  a010=(a010+a013);
  a013=(a010/a079);
  a131=(a010*a075);
  a029=(a029*a021);
  a133=(a133*a028);
  a029=(a029+a133);
  a026=(a003*a026);
  a026=(a026/a033);
  a030=(a030*a020);
  a026=(a026-a030);
  a031=(a031*a019);
  a031=(a031/a033);
  a026=(a026+a031);
  a026=(a026*a011);
  a029=(a029-a026);
  a037=(a037*a122);
  a029=(a029-a037);
  a034=(a034*a103);
  a029=(a029+a034);
  a034=(a027*a115);
  a029=(a029-a034);
  a034=(a012*a073);
  a034=(a029*a034);
  a047=(a047*a021);
  a032=(a032*a028);
  a047=(a047+a032);
  a050=(a050*a004);
  a050=(a050/a053);
  a048=(a048*a046);
  a050=(a050-a048);
  a041=(a041*a025);
  a041=(a041/a053);
  a050=(a050+a041);
  a050=(a050*a011);
  a047=(a047-a050);
  a056=(a056*a122);
  a047=(a047-a056);
  a054=(a054*a103);
  a047=(a047+a054);
  a054=(a042*a115);
  a047=(a047-a054);
  a054=(a012*a040);
  a054=(a047*a054);
  a034=(a034+a054);
  a063=(a063*a021);
  a045=(a045*a028);
  a063=(a063+a045);
  a067=(a067*a017);
  a067=(a067/a069);
  a064=(a064*a062);
  a067=(a067-a064);
  a059=(a059*a134);
  a059=(a059/a069);
  a067=(a067+a059);
  a067=(a067*a011);
  a063=(a063-a067);
  a036=(a036*a122);
  a063=(a063-a036);
  a070=(a070*a103);
  a063=(a063+a070);
  a115=(a061*a115);
  a063=(a063-a115);
  a012=(a012*a077);
  a012=(a063*a012);
  a034=(a034+a012);
  a012=(a034*a039);
  a131=(a131+a012);
  a012=(a116*a081);
  a080=(a023*a080);
  a082=(a049*a082);
  a080=(a080+a082);
  a083=(a060*a083);
  a080=(a080+a083);
  a083=(a003*a035);
  a083=(a029*a083);
  a080=(a080+a083);
  a083=(a003*a055);
  a083=(a047*a083);
  a080=(a080+a083);
  a003=(a003*a071);
  a003=(a063*a003);
  a080=(a080+a003);
  a012=(a012*a080);
  a131=(a131+a012);
  a012=casadi_sq(a079);
  a131=(a131/a012);
  a012=(a131*a039);
  a013=(a013-a012);
  a013=(a013*a088);
  a084=(a084+a013);
  a013=(a131*a081);
  a012=(a080/a079);
  a013=(a013-a012);
  a012=(a013*a094);
  a084=(a084+a012);
  a012=PMPM_R(2.5000000000000000e-01);
  a105=casadi_sq(a105);
  a105=(a012*a105);
  a095=(a105/a095);
  a084=(a084*a095);
  a097=(a097-a084);
  a084=PMPM_R(6.);
  a095=arg[8][3];
  a003=(a084<=a095);
  a083=arg[11][0];
  a082=arg[12][10];
  a082=(a083*a082);
  a082=(a089*a082);
  a115=(-a082);
  a070=casadi_fmax(a001,a115);
  a003=(a003?a070:0);
  a070=-PMPM_R(6.);
  a036=(a095<=a070);
  a115=casadi_fmin(a001,a115);
  a036=(a036?a115:0);
  a003=(a003+a036);
  a003=(a003+a082);
  a097=(a097-a003);
  a082=arg[7][0];
  a036=(a075*a082);
  a097=(a097+a036);
  a036=arg[7][1];
  a115=(a081*a036);
  a097=(a097+a115);
  a115=arg[12][2];
  a067=(a088*a115);
  a086=(a086-a118);
  a118=(a067+a086);
  a011=(a034*a118);
  a097=(a097-a011);
  a011=arg[12][3];
  a059=(a094*a011);
  a092=(a092-a110);
  a110=(a059+a092);
  a134=(a080*a110);
  a097=(a097-a134);
  a124=(a124*a087);
  a087=(a075*a124);
  a097=(a097-a087);
  a115=(a128*a115);
  a087=(a075*a115);
  a097=(a097-a087);
  a129=(a129*a093);
  a093=(a081*a129);
  a097=(a097-a093);
  a011=(a130*a011);
  a093=(a081*a011);
  a097=(a097-a093);
  a093=arg[8][0];
  a120=(a120*a093);
  a097=(a097-a120);
  a120=arg[8][1];
  a125=(a125*a120);
  a097=(a097-a125);
  a125=arg[8][2];
  a112=(a112*a125);
  a097=(a097-a112);
  a112=(a075/a079);
  a087=(a112*a094);
  a134=(a090*a088);
  a087=(a087-a134);
  a101=(a101*a014);
  a134=(a087*a101);
  a064=(a089*a102);
  a134=(a134-a064);
  a064=arg[12][7];
  a064=(a083*a064);
  a134=(a134*a064);
  a064=(a000<=a093);
  a062=casadi_fmax(a001,a134);
  a064=(a064?a062:0);
  a062=PMPM_R(5.0000000000000003e-02);
  a017=(a093<=a062);
  a045=casadi_fmin(a001,a134);
  a017=(a017?a045:0);
  a064=(a064+a017);
  a134=(a134-a064);
  a064=(a134*a102);
  a097=(a097+a064);
  a064=(a000<=a120);
  a017=(a089*a109);
  a108=(a108*a015);
  a045=(a087*a108);
  a017=(a017+a045);
  a045=arg[12][8];
  a045=(a083*a045);
  a017=(a017*a045);
  a045=(-a017);
  a028=casadi_fmax(a001,a045);
  a064=(a064?a028:0);
  a028=(a120<=a062);
  a045=casadi_fmin(a001,a045);
  a028=(a028?a045:0);
  a064=(a064+a028);
  a064=(a064+a017);
  a017=(a064*a109);
  a097=(a097-a017);
  a017=(a089*a113);
  a028=arg[12][9];
  a028=(a083*a028);
  a017=(a017*a028);
  a028=(a000<=a125);
  a045=casadi_fmax(a001,a017);
  a028=(a028?a045:0);
  a045=(a125<=a062);
  a021=casadi_fmin(a001,a017);
  a045=(a045?a021:0);
  a028=(a028+a045);
  a017=(a017-a028);
  a028=(a017*a113);
  a097=(a097-a028);
  a028=-PMPM_R(2.5000000000000000e-01);
  a045=PMPM_R(8473.);
  a021=PMPM_R(3.3333333333333335e+00);
  a054=PMPM_R(3.5999999999999999e-01);
  a033=(a054-a033);
  a056=(a021*a033);
  a050=casadi_sq(a056);
  a050=(a045*a050);
  a041=-PMPM_R(2.9500000000000000e+01);
  a050=(a050+a041);
  a025=-PMPM_R(10440.);
  a048=(a025*a033);
  a050=(a050+a048);
  a048=PMPM_R(4.2700000000000004e-03);
  a056=(a000-a056);
  a046=casadi_sq(a056);
  a004=(a048*a046);
  a032=-PMPM_R(1.6999999999999999e-03);
  a004=(a004+a032);
  a037=arg[3][0];
  a026=(a004*a037);
  a050=(a050+a026);
  a026=(a073*a050);
  a053=(a054-a053);
  a031=(a021*a053);
  a019=casadi_sq(a031);
  a019=(a045*a019);
  a019=(a019+a041);
  a030=(a025*a053);
  a019=(a019+a030);
  a031=(a000-a031);
  a030=casadi_sq(a031);
  a020=(a048*a030);
  a020=(a020+a032);
  a133=arg[3][1];
  a008=(a020*a133);
  a019=(a019+a008);
  a008=(a040*a019);
  a026=(a026+a008);
  a054=(a054-a069);
  a021=(a021*a054);
  a069=casadi_sq(a021);
  a045=(a045*a069);
  a045=(a045+a041);
  a041=(a025*a054);
  a045=(a045+a041);
  a021=(a000-a021);
  a041=casadi_sq(a021);
  a048=(a048*a041);
  a048=(a048+a032);
  a032=arg[3][2];
  a069=(a048*a032);
  a045=(a045+a069);
  a069=(a077*a045);
  a026=(a026+a069);
  a096=(a096*a105);
  a105=(a095-a096);
  a069=(a075*a086);
  a105=(a105-a069);
  a069=(a081*a092);
  a105=(a105-a069);
  a069=(a075*a067);
  a105=(a105-a069);
  a069=(a081*a059);
  a105=(a105-a069);
  a102=(a102*a093);
  a105=(a105+a102);
  a109=(a109*a120);
  a105=(a105+a109);
  a113=(a113*a125);
  a105=(a105-a113);
  a113=(a026-a105);
  a109=(a028*a113);
  a102=PMPM_R(3.9999999999999991e-01);
  a069=(a073*a085);
  a027=(a027*a111);
  a069=(a069+a027);
  a027=(a035*a091);
  a069=(a069+a027);
  a027=PMPM_R(4.9377420114420281e-03);
  a008=(a027*a046);
  a009=-PMPM_R(1.9600732691729883e-03);
  a008=(a008+a009);
  a008=(a069*a008);
  a044=PMPM_R(5.8802198075189646e-04);
  a065=(a044*a056);
  a068=-PMPM_R(8.3972065213075830e-01);
  a046=(a068*a046);
  a046=(a046+a000);
  a065=(a065*a046);
  a046=PMPM_R(1.0000000000000001e-05);
  a065=(a065+a046);
  a008=(a008/a065);
  a058=PMPM_R(101325.);
  a066=(a058+a037);
  a008=(a008*a066);
  a008=(a008*a004);
  a006=(a008*a073);
  a018=casadi_sq(a006);
  a018=(a018+a104);
  a018=pmpm_sqrt(a018);
  a018=(a102*a018);
  a052=PMPM_R(6.0660029999992510e+01);
  a132=arg[12][28];
  a132=(a052+a132);
  a018=(a018+a132);
  a132=(a040*a085);
  a042=(a042*a111);
  a132=(a132+a042);
  a042=(a055*a091);
  a132=(a132+a042);
  a042=(a027*a030);
  a042=(a042+a009);
  a042=(a132*a042);
  a051=(a044*a031);
  a030=(a068*a030);
  a030=(a030+a000);
  a051=(a051*a030);
  a051=(a051+a046);
  a042=(a042/a051);
  a030=(a058+a133);
  a042=(a042*a030);
  a042=(a042*a020);
  a043=(a042*a040);
  a024=casadi_sq(a043);
  a024=(a024+a104);
  a024=pmpm_sqrt(a024);
  a024=(a102*a024);
  a018=(a018+a024);
  a024=(a077*a085);
  a061=(a061*a111);
  a024=(a024+a061);
  a091=(a071*a091);
  a024=(a024+a091);
  a027=(a027*a041);
  a027=(a027+a009);
  a027=(a024*a027);
  a044=(a044*a021);
  a068=(a068*a041);
  a068=(a068+a000);
  a044=(a044*a068);
  a044=(a044+a046);
  a027=(a027/a044);
  a046=(a058+a032);
  a027=(a027*a046);
  a027=(a027*a048);
  a068=(a027*a077);
  a041=casadi_sq(a068);
  a041=(a041+a104);
  a041=pmpm_sqrt(a041);
  a041=(a102*a041);
  a018=(a018+a041);
  a041=PMPM_R(1.6949202722427024e-05);
  a009=PMPM_R(8.4134049999999988e+04);
  a065=(a009/a065);
  a091=casadi_sq(a065);
  a061=casadi_sq(a004);
  a091=(a091*a061);
  a061=(a041*a091);
  a074=(a074*a061);
  a074=(a074+a104);
  a074=pmpm_sqrt(a074);
  a074=(a102*a074);
  a018=(a018+a074);
  a051=(a009/a051);
  a074=casadi_sq(a051);
  a111=casadi_sq(a020);
  a074=(a074*a111);
  a111=(a041*a074);
  a076=(a076*a111);
  a076=(a076+a104);
  a076=pmpm_sqrt(a076);
  a076=(a102*a076);
  a018=(a018+a076);
  a009=(a009/a044);
  a044=casadi_sq(a009);
  a076=casadi_sq(a048);
  a044=(a044*a076);
  a041=(a041*a044);
  a078=(a078*a041);
  a078=(a078+a104);
  a078=pmpm_sqrt(a078);
  a078=(a102*a078);
  a018=(a018+a078);
  a018=casadi_sq(a018);
  a109=(a109*a018);
  a018=arg[12][23];
  a109=(a109/a018);
  a018=(a097+a109);
  a078=arg[9][6];
  a018=(a018-a078);
  a029=(a029*a050);
  a047=(a047*a019);
  a029=(a029+a047);
  a063=(a063*a045);
  a029=(a029+a063);
  a063=PMPM_R(1.8828888888888891e+05);
  a033=(a063*a033);
  a033=(a033+a025);
  a047=-PMPM_R(2.8466666666666671e-02);
  a056=(a047*a056);
  a056=(a056*a037);
  a033=(a033+a056);
  a069=(a069*a033);
  a033=(a069*a073);
  a029=(a029+a033);
  a053=(a063*a053);
  a053=(a053+a025);
  a031=(a047*a031);
  a031=(a031*a133);
  a053=(a053+a031);
  a132=(a132*a053);
  a053=(a132*a040);
  a029=(a029+a053);
  a063=(a063*a054);
  a063=(a063+a025);
  a047=(a047*a021);
  a047=(a047*a032);
  a063=(a063+a047);
  a024=(a024*a063);
  a063=(a024*a077);
  a029=(a029+a063);
  a018=(a018-a029);
  a018=(a018-a089);
  a089=arg[9][0];
  a029=(a006*a089);
  a018=(a018+a029);
  a029=arg[9][1];
  a063=(a043*a029);
  a018=(a018+a063);
  a063=arg[9][2];
  a047=(a068*a063);
  a018=(a018+a047);
  a047=arg[12][4];
  a047=(a113*a047);
  a018=(a018-a047);
  a047=-PMPM_R(3.3333333333333331e-01);
  a032=(a047*a071);
  a021=PMPM_R(3.3333333333333331e-01);
  a025=(a021*a055);
  a054=(a032+a025);
  a053=(a054*a073);
  a031=(a021*a035);
  a032=(a032+a031);
  a133=(a032*a040);
  a053=(a053-a133);
  a031=(a031-a025);
  a025=(a031*a077);
  a053=(a053+a025);
  a054=(a054/a053);
  a054=(a018*a054);
  a025=arg[12][22];
  a133=(a087/a025);
  a002=(a002*a133);
  a033=casadi_sq(a101);
  a033=(a033+a104);
  a033=pmpm_sqrt(a033);
  a056=(a098*a033);
  a037=PMPM_R(1.2012955999998500e+01);
  a076=arg[12][27];
  a037=(a037+a076);
  a056=(a056+a037);
  a037=casadi_sq(a108);
  a037=(a037+a104);
  a037=pmpm_sqrt(a037);
  a076=(a098*a037);
  a056=(a056+a076);
  a002=(a002*a056);
  a100=(a116*a100);
  a099=(a099+a100);
  a099=(a099*a123);
  a114=(a114*a117);
  a099=(a099+a114);
  a114=casadi_sq(a014);
  a114=(a119*a114);
  a099=(a099-a114);
  a122=(a122*a014);
  a122=(a122*a085);
  a099=(a099-a122);
  a122=(a098*a101);
  a122=(a099*a122);
  a122=(a122/a033);
  a116=(a116*a107);
  a116=(a116-a106);
  a116=(a116*a127);
  a126=(a126*a117);
  a116=(a116+a126);
  a126=casadi_sq(a015);
  a119=(a119*a126);
  a116=(a116+a119);
  a103=(a103*a015);
  a103=(a103*a085);
  a116=(a116+a103);
  a098=(a098*a108);
  a098=(a116*a098);
  a098=(a098/a037);
  a122=(a122+a098);
  a002=(a002*a122);
  a112=(a112*a130);
  a090=(a090*a128);
  a112=(a112-a090);
  a013=(a013*a088);
  a112=(a112+a013);
  a034=(a034/a079);
  a131=(a131*a075);
  a034=(a034-a131);
  a034=(a034*a094);
  a112=(a112+a034);
  a056=casadi_sq(a056);
  a012=(a012*a056);
  a025=(a012/a025);
  a112=(a112*a025);
  a002=(a002-a112);
  a112=arg[8][4];
  a025=(a084<=a112);
  a056=arg[12][11];
  a056=(a083*a056);
  a056=(a087*a056);
  a034=(-a056);
  a131=casadi_fmax(a001,a034);
  a025=(a025?a131:0);
  a131=(a112<=a070);
  a034=casadi_fmin(a001,a034);
  a131=(a131?a034:0);
  a025=(a025+a131);
  a025=(a025+a056);
  a002=(a002-a025);
  a082=(a081*a082);
  a002=(a002+a082);
  a036=(a039*a036);
  a002=(a002+a036);
  a080=(a080*a118);
  a002=(a002-a080);
  a010=(a010*a110);
  a002=(a002-a010);
  a124=(a081*a124);
  a002=(a002-a124);
  a115=(a081*a115);
  a002=(a002-a115);
  a129=(a039*a129);
  a002=(a002-a129);
  a011=(a039*a011);
  a002=(a002-a011);
  a099=(a099*a093);
  a002=(a002-a099);
  a116=(a116*a120);
  a002=(a002+a116);
  a116=(a134*a101);
  a002=(a002-a116);
  a116=(a064*a108);
  a002=(a002-a116);
  a116=(a035*a050);
  a099=(a055*a019);
  a116=(a116+a099);
  a099=(a071*a045);
  a116=(a116+a099);
  a133=(a133*a012);
  a012=(a112-a133);
  a086=(a081*a086);
  a012=(a012-a086);
  a092=(a039*a092);
  a012=(a012-a092);
  a081=(a081*a067);
  a012=(a012-a081);
  a039=(a039*a059);
  a012=(a012-a039);
  a101=(a101*a093);
  a012=(a012-a101);
  a108=(a108*a120);
  a012=(a012+a108);
  a108=(a116-a012);
  a101=(a028*a108);
  a039=(a008*a035);
  a059=casadi_sq(a039);
  a059=(a059+a104);
  a059=pmpm_sqrt(a059);
  a059=(a102*a059);
  a081=arg[12][29];
  a052=(a052+a081);
  a059=(a059+a052);
  a052=(a042*a055);
  a081=casadi_sq(a052);
  a081=(a081+a104);
  a081=pmpm_sqrt(a081);
  a081=(a102*a081);
  a059=(a059+a081);
  a081=(a027*a071);
  a067=casadi_sq(a081);
  a067=(a067+a104);
  a067=pmpm_sqrt(a067);
  a067=(a102*a067);
  a059=(a059+a067);
  a038=(a038*a061);
  a038=(a038+a104);
  a038=pmpm_sqrt(a038);
  a038=(a102*a038);
  a059=(a059+a038);
  a057=(a057*a111);
  a057=(a057+a104);
  a057=pmpm_sqrt(a057);
  a057=(a102*a057);
  a059=(a059+a057);
  a072=(a072*a041);
  a072=(a072+a104);
  a072=pmpm_sqrt(a072);
  a072=(a102*a072);
  a059=(a059+a072);
  a059=casadi_sq(a059);
  a101=(a101*a059);
  a059=arg[12][24];
  a101=(a101/a059);
  a059=(a002+a101);
  a072=arg[9][7];
  a059=(a059-a072);
  a023=(a023*a050);
  a049=(a049*a019);
  a023=(a023+a049);
  a060=(a060*a045);
  a023=(a023+a060);
  a060=(a069*a035);
  a023=(a023+a060);
  a060=(a132*a055);
  a023=(a023+a060);
  a060=(a024*a071);
  a023=(a023+a060);
  a059=(a059-a023);
  a059=(a059-a087);
  a087=(a039*a089);
  a059=(a059+a087);
  a087=(a052*a029);
  a059=(a059+a087);
  a087=(a081*a063);
  a059=(a059+a087);
  a087=arg[12][5];
  a087=(a108*a087);
  a059=(a059-a087);
  a087=(a047*a077);
  a023=(a021*a040);
  a060=(a087+a023);
  a060=(a060/a053);
  a060=(a059*a060);
  a054=(a054-a060);
  a060=(a040*a071);
  a049=(a055*a077);
  a060=(a060-a049);
  a060=(a060/a053);
  a008=(a047*a008);
  a049=casadi_sq(a008);
  a049=(a049+a104);
  a049=pmpm_sqrt(a049);
  a049=(a102*a049);
  a041=PMPM_R(6.0012029999992501e+02);
  a057=arg[12][30];
  a041=(a041+a057);
  a049=(a049+a041);
  a042=(a047*a042);
  a041=casadi_sq(a042);
  a041=(a041+a104);
  a041=pmpm_sqrt(a041);
  a041=(a102*a041);
  a049=(a049+a041);
  a047=(a047*a027);
  a027=casadi_sq(a047);
  a027=(a027+a104);
  a027=pmpm_sqrt(a027);
  a027=(a102*a027);
  a049=(a049+a027);
  a027=PMPM_R(1.8832447469363360e-06);
  a091=(a027*a091);
  a091=(a091+a104);
  a091=pmpm_sqrt(a091);
  a091=(a102*a091);
  a049=(a049+a091);
  a074=(a027*a074);
  a074=(a074+a104);
  a074=pmpm_sqrt(a074);
  a074=(a102*a074);
  a049=(a049+a074);
  a027=(a027*a044);
  a027=(a027+a104);
  a027=pmpm_sqrt(a027);
  a102=(a102*a027);
  a049=(a049+a102);
  a049=casadi_sq(a049);
  a050=(a021*a050);
  a019=(a021*a019);
  a050=(a050+a019);
  a045=(a021*a045);
  a050=(a050+a045);
  a045=-PMPM_R(150.);
  a045=(a050+a045);
  a028=(a028*a045);
  a049=(a049*a028);
  a028=arg[12][25];
  a049=(a049/a028);
  a028=arg[9][8];
  a019=(a049-a028);
  a069=(a021*a069);
  a132=(a021*a132);
  a069=(a069+a132);
  a024=(a021*a024);
  a069=(a069+a024);
  a019=(a019-a069);
  a069=(a008*a089);
  a019=(a019-a069);
  a069=(a042*a029);
  a019=(a019-a069);
  a069=(a047*a063);
  a019=(a019-a069);
  a069=arg[12][6];
  a069=(a045*a069);
  a019=(a019-a069);
  a060=(a060*a019);
  a054=(a054+a060);
  a054=(a054/a065);
  a054=(a054/a004);
  a060=arg[9][3];
  a054=(a054/a060);
  a069=PMPM_R(4.1169409423049810e-06);
  a024=PMPM_R(1.7521702631525972e-07);
  a132=PMPM_R(5.2828178771717416e-01);
  a102=(a001<a054);
  a027=(a102?a066:0);
  a104=(!a102);
  a044=(a104?a058:0);
  a027=(a027+a044);
  a044=PMPM_R(581325.);
  a102=(a102?a044:0);
  a104=(a104?a066:0);
  a102=(a102+a104);
  a027=(a027/a102);
  a027=casadi_fmax(a132,a027);
  a027=casadi_fmin(a000,a027);
  a104=PMPM_R(7.1428571428571430e-01);
  a066=pmpm_pow(a027,a104);
  a027=(a027/a066);
  a027=(a000-a027);
  a027=pmpm_sqrt(a027);
  a074=PMPM_R(1.5617376188860607e-01);
  a066=(a074*a066);
  a027=(a027*a066);
  a027=(a024*a027);
  a027=(a027*a102);
  a027=casadi_fmax(a069,a027);
  a102=(a054/a027);
  a066=casadi_fmax(a001,a102);
  a066=casadi_fmin(a000,a066);
  res[0][0]=a066;
  a091=(a021*a073);
  a087=(a087+a091);
  a087=(a087/a053);
  a087=(a059*a087);
  a032=(a032/a053);
  a032=(a018*a032);
  a087=(a087-a032);
  a032=(a035*a077);
  a041=(a073*a071);
  a032=(a032-a041);
  a032=(a032/a053);
  a032=(a032*a019);
  a087=(a087+a032);
  a087=(a087/a051);
  a087=(a087/a020);
  a032=arg[9][4];
  a087=(a087/a032);
  a041=(a001<a087);
  a057=(a041?a030:0);
  a111=(!a041);
  a038=(a111?a058:0);
  a057=(a057+a038);
  a041=(a041?a044:0);
  a111=(a111?a030:0);
  a041=(a041+a111);
  a057=(a057/a041);
  a057=casadi_fmax(a132,a057);
  a057=casadi_fmin(a000,a057);
  a111=pmpm_pow(a057,a104);
  a057=(a057/a111);
  a057=(a000-a057);
  a057=pmpm_sqrt(a057);
  a111=(a074*a111);
  a057=(a057*a111);
  a057=(a024*a057);
  a057=(a057*a041);
  a057=casadi_fmax(a069,a057);
  a041=(a087/a057);
  a111=casadi_fmax(a001,a041);
  a111=casadi_fmin(a000,a111);
  res[0][1]=a111;
  a031=(a031/a053);
  a018=(a018*a031);
  a023=(a023-a091);
  a023=(a023/a053);
  a059=(a059*a023);
  a018=(a018+a059);
  a059=(a073*a055);
  a023=(a035*a040);
  a059=(a059-a023);
  a059=(a059/a053);
  a059=(a059*a019);
  a018=(a018+a059);
  a018=(a018/a009);
  a018=(a018/a048);
  a059=arg[9][5];
  a018=(a018/a059);
  a019=(a001<a018);
  a053=(a019?a046:0);
  a023=(!a019);
  a058=(a023?a058:0);
  a053=(a053+a058);
  a019=(a019?a044:0);
  a023=(a023?a046:0);
  a019=(a019+a023);
  a053=(a053/a019);
  a132=casadi_fmax(a132,a053);
  a132=casadi_fmin(a000,a132);
  a104=pmpm_pow(a132,a104);
  a132=(a132/a104);
  a132=(a000-a132);
  a132=pmpm_sqrt(a132);
  a074=(a074*a104);
  a132=(a132*a074);
  a024=(a024*a132);
  a024=(a024*a019);
  a069=casadi_fmax(a069,a024);
  a024=(a018/a069);
  a019=casadi_fmax(a001,a024);
  a019=casadi_fmin(a000,a019);
  res[0][2]=a019;
  a102=(-a102);
  a102=casadi_fmax(a001,a102);
  a102=casadi_fmin(a000,a102);
  res[1][0]=a102;
  a041=(-a041);
  a041=casadi_fmax(a001,a041);
  a041=casadi_fmin(a000,a041);
  res[1][1]=a041;
  a024=(-a024);
  a024=casadi_fmax(a001,a024);
  a024=casadi_fmin(a000,a024);
  res[1][2]=a024;
  a132=PMPM_R(5.0000000000000001e-03);
  a134=(a132*a134);
  a134=(a134+a093);
  a134=casadi_fmax(a062,a134);
  a134=casadi_fmin(a000,a134);
  res[2][0]=a134;
  a064=(a132*a064);
  a120=(a120-a064);
  a120=casadi_fmax(a062,a120);
  a120=casadi_fmin(a000,a120);
  res[2][1]=a120;
  a017=(a132*a017);
  a017=(a017+a125);
  a062=casadi_fmax(a062,a017);
  a062=casadi_fmin(a000,a062);
  res[2][2]=a062;
  a003=(a132*a003);
  a095=(a095-a003);
  a095=casadi_fmax(a070,a095);
  a095=casadi_fmin(a084,a095);
  res[2][3]=a095;
  a025=(a132*a025);
  a112=(a112-a025);
  a070=casadi_fmax(a070,a112);
  a084=casadi_fmin(a084,a070);
  res[2][4]=a084;
  a084=PMPM_R(1.3999999999999999e+00);
  a008=(a008*a045);
  a006=(a113*a006);
  a039=(a108*a039);
  a006=(a006+a039);
  a008=(a008-a006);
  a006=arg[12][12];
  a006=(a083*a006);
  a008=(a008*a006);
  a006=(a084<=a089);
  a039=casadi_fmax(a001,a008);
  a006=(a006?a039:0);
  a039=(a089<=a000);
  a070=casadi_fmin(a001,a008);
  a039=(a039?a070:0);
  a006=(a006+a039);
  a008=(a008-a006);
  a008=(a132*a008);
  a008=(a008+a089);
  a008=casadi_fmax(a000,a008);
  a008=casadi_fmin(a084,a008);
  res[3][0]=a008;
  a042=(a042*a045);
  a043=(a113*a043);
  a052=(a108*a052);
  a043=(a043+a052);
  a042=(a042-a043);
  a043=arg[12][13];
  a043=(a083*a043);
  a042=(a042*a043);
  a043=(a084<=a029);
  a052=casadi_fmax(a001,a042);
  a043=(a043?a052:0);
  a052=(a029<=a000);
  a008=casadi_fmin(a001,a042);
  a052=(a052?a008:0);
  a043=(a043+a052);
  a042=(a042-a043);
  a042=(a132*a042);
  a042=(a042+a029);
  a042=casadi_fmax(a000,a042);
  a042=casadi_fmin(a084,a042);
  res[3][1]=a042;
  a047=(a047*a045);
  a068=(a113*a068);
  a081=(a108*a081);
  a068=(a068+a081);
  a047=(a047-a068);
  a068=arg[12][14];
  a068=(a083*a068);
  a047=(a047*a068);
  a068=(a084<=a063);
  a081=casadi_fmax(a001,a047);
  a068=(a068?a081:0);
  a081=(a063<=a000);
  a042=casadi_fmin(a001,a047);
  a081=(a081?a042:0);
  a068=(a068+a081);
  a047=(a047-a068);
  a047=(a132*a047);
  a047=(a047+a063);
  a047=casadi_fmax(a000,a047);
  a047=casadi_fmin(a084,a047);
  res[3][2]=a047;
  a065=(a065*a004);
  a004=arg[10][0];
  a065=(a065*a004);
  a073=(a073*a065);
  a073=(a113*a073);
  a035=(a035*a065);
  a035=(a108*a035);
  a073=(a073+a035);
  a065=(a021*a065);
  a065=(a045*a065);
  a073=(a073+a065);
  a065=arg[12][15];
  a065=(a083*a065);
  a073=(a073*a065);
  a065=(a084<=a060);
  a035=casadi_fmax(a001,a073);
  a065=(a065?a035:0);
  a035=(a060<=a000);
  a004=casadi_fmin(a001,a073);
  a035=(a035?a004:0);
  a065=(a065+a035);
  a073=(a073-a065);
  a073=(a132*a073);
  a073=(a073+a060);
  a073=casadi_fmax(a000,a073);
  a073=casadi_fmin(a084,a073);
  res[3][3]=a073;
  a051=(a051*a020);
  a020=arg[10][1];
  a051=(a051*a020);
  a040=(a040*a051);
  a040=(a113*a040);
  a055=(a055*a051);
  a055=(a108*a055);
  a040=(a040+a055);
  a051=(a021*a051);
  a051=(a045*a051);
  a040=(a040+a051);
  a051=arg[12][16];
  a051=(a083*a051);
  a040=(a040*a051);
  a051=(a084<=a032);
  a055=casadi_fmax(a001,a040);
  a051=(a051?a055:0);
  a055=(a032<=a000);
  a020=casadi_fmin(a001,a040);
  a055=(a055?a020:0);
  a051=(a051+a055);
  a040=(a040-a051);
  a040=(a132*a040);
  a040=(a040+a032);
  a040=casadi_fmax(a000,a040);
  a040=casadi_fmin(a084,a040);
  res[3][4]=a040;
  a009=(a009*a048);
  a048=arg[10][2];
  a009=(a009*a048);
  a077=(a077*a009);
  a077=(a113*a077);
  a071=(a071*a009);
  a071=(a108*a071);
  a077=(a077+a071);
  a021=(a021*a009);
  a021=(a045*a021);
  a077=(a077+a021);
  a021=arg[12][17];
  a021=(a083*a021);
  a077=(a077*a021);
  a021=(a084<=a059);
  a009=casadi_fmax(a001,a077);
  a021=(a021?a009:0);
  a009=(a059<=a000);
  a071=casadi_fmin(a001,a077);
  a009=(a009?a071:0);
  a021=(a021+a009);
  a077=(a077-a021);
  a077=(a132*a077);
  a077=(a077+a059);
  a000=casadi_fmax(a000,a077);
  a084=casadi_fmin(a084,a000);
  res[3][5]=a084;
  a084=PMPM_R(30.);
  a000=-PMPM_R(30.);
  a077=arg[12][18];
  a077=(a083*a077);
  a077=(a113*a077);
  a059=(a084<=a078);
  a021=casadi_fmax(a001,a077);
  a059=(a059?a021:0);
  a021=(a078<=a000);
  a009=casadi_fmin(a001,a077);
  a021=(a021?a009:0);
  a059=(a059+a021);
  a077=(a077-a059);
  a077=(a132*a077);
  a077=(a077+a078);
  a077=casadi_fmax(a000,a077);
  a077=casadi_fmin(a084,a077);
  res[3][6]=a077;
  a077=arg[12][19];
  a077=(a083*a077);
  a077=(a108*a077);
  a078=(a084<=a072);
  a059=casadi_fmax(a001,a077);
  a078=(a078?a059:0);
  a059=(a072<=a000);
  a021=casadi_fmin(a001,a077);
  a059=(a059?a021:0);
  a078=(a078+a059);
  a077=(a077-a078);
  a077=(a132*a077);
  a077=(a077+a072);
  a000=casadi_fmax(a000,a077);
  a084=casadi_fmin(a084,a000);
  res[3][7]=a084;
  a084=PMPM_R(300.);
  a000=-PMPM_R(300.);
  a077=arg[12][20];
  a083=(a083*a077);
  a083=(a045*a083);
  a077=(a084<=a028);
  a072=casadi_fmax(a001,a083);
  a077=(a077?a072:0);
  a072=(a028<=a000);
  a078=casadi_fmin(a001,a083);
  a072=(a072?a078:0);
  a077=(a077+a072);
  a083=(a083-a077);
  a132=(a132*a083);
  a132=(a132+a028);
  a000=casadi_fmax(a000,a132);
  a084=casadi_fmin(a084,a000);
  res[3][8]=a084;
  res[4][0]=a054;
  res[4][1]=a087;
  res[4][2]=a018;
  a066=(a066-a102);
  a066=(a066*a027);
  res[5][0]=a066;
  a111=(a111-a041);
  a111=(a111*a057);
  res[5][1]=a111;
  a019=(a019-a024);
  a019=(a019*a069);
  res[5][2]=a019;
  res[6][0]=a007;
  res[6][1]=a005;
  res[7][0]=a088;
  res[7][1]=a094;
  res[8][0]=a113;
  res[8][1]=a108;
  res[8][2]=a045;
  res[9][0]=a105;
  res[9][1]=a012;
  a012=PMPM_R(150.);
  res[9][2]=a012;
  res[10][0]=a026;
  res[10][1]=a116;
  res[10][2]=a050;
  res[11][0]=a097;
  res[11][1]=a002;
  res[11][2]=a001;
  a096=(-a096);
  res[12][0]=a096;
  a133=(-a133);
  res[12][1]=a133;
  res[13][0]=a109;
  res[13][1]=a101;
  res[13][2]=a049;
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
    case 2: return "beta_p_next";
    case 3: return "beta_tau_next";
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
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
  a00=PMPM_R(1.);
  a01=PMPM_R(0.);
  a02=arg[2][0];
  a03=PMPM_R(480000.);
  a04=PMPM_R(150.);
  a05=PMPM_R(5.0000000000000017e-02);
  a06=-PMPM_R(5.0000000000000017e-02);
  a07=arg[0][1];
  a08=pmpm_cos(a07);
  a09=arg[0][0];
  a10=pmpm_sin(a09);
  a11=(a08*a10);
  a12=(a06*a11);
  a13=-PMPM_R(8.6602540378443865e-02);
  a14=pmpm_sin(a07);
  a15=(a13*a14);
  a12=(a12-a15);
  a15=(a05*a12);
  a16=-PMPM_R(3.3000000000000002e-01);
  a17=arg[0][2];
  a18=pmpm_cos(a17);
  a19=pmpm_cos(a09);
  a20=(a18*a19);
  a10=(a10*a14);
  a17=pmpm_sin(a17);
  a21=(a10*a17);
  a20=(a20+a21);
  a21=(a06*a20);
  a22=(a08*a17);
  a23=(a13*a22);
  a21=(a21+a23);
  a23=(a16*a21);
  a15=(a15+a23);
  a05=(a21+a05);
  a05=casadi_sq(a05);
  a10=(a10*a18);
  a19=(a19*a17);
  a10=(a10-a19);
  a19=(a06*a10);
  a08=(a08*a18);
  a23=(a13*a08);
  a19=(a19+a23);
  a23=PMPM_R(8.6602540378443865e-02);
  a24=(a19+a23);
  a24=casadi_sq(a24);
  a05=(a05+a24);
  a24=PMPM_R(3.3000000000000002e-01);
  a25=(a12+a24);
  a25=casadi_sq(a25);
  a05=(a05+a25);
  a05=pmpm_sqrt(a05);
  a15=(a15/a05);
  a25=(a15*a08);
  a26=(a24*a19);
  a13=(a13*a12);
  a26=(a26+a13);
  a26=(a26/a05);
  a13=(a26*a22);
  a25=(a25+a13);
  a23=(a23*a21);
  a06=(a06*a19);
  a23=(a23+a06);
  a23=(a23/a05);
  a23=(a23*a14);
  a25=(a25-a23);
  a23=PMPM_R(8.6602540378443837e-02);
  a06=-PMPM_R(5.0000000000000044e-02);
  a19=(a06*a11);
  a21=(a23*a14);
  a19=(a19-a21);
  a21=(a23*a19);
  a13=(a06*a10);
  a12=(a23*a08);
  a13=(a13+a12);
  a12=(a24*a13);
  a21=(a21+a12);
  a12=(a06*a20);
  a23=(a23*a22);
  a12=(a12+a23);
  a23=PMPM_R(5.0000000000000044e-02);
  a27=(a12+a23);
  a27=casadi_sq(a27);
  a28=(a19+a24);
  a28=casadi_sq(a28);
  a27=(a27+a28);
  a28=-PMPM_R(8.6602540378443837e-02);
  a29=(a13+a28);
  a29=casadi_sq(a29);
  a27=(a27+a29);
  a27=pmpm_sqrt(a27);
  a21=(a21/a27);
  a29=(a21*a18);
  a23=(a23*a19);
  a19=(a16*a12);
  a23=(a23+a19);
  a23=(a23/a27);
  a19=(a23*a17);
  a29=(a29-a19);
  a19=(a25*a29);
  a26=(a26*a18);
  a15=(a15*a17);
  a26=(a26-a15);
  a23=(a23*a08);
  a21=(a21*a22);
  a23=(a23+a21);
  a28=(a28*a12);
  a06=(a06*a13);
  a28=(a28+a06);
  a28=(a28/a27);
  a28=(a28*a14);
  a23=(a23-a28);
  a28=(a26*a23);
  a19=(a19-a28);
  a28=-PMPM_R(3.3333333333333331e-01);
  a06=(a28*a29);
  a13=PMPM_R(3.3333333333333331e-01);
  a12=(a13*a26);
  a21=(a06+a12);
  a15=-PMPM_R(1.0000000000000001e-01);
  a30=PMPM_R(1.0000000000000001e-01);
  a11=(a30*a11);
  a31=PMPM_R(6.1232339957367663e-18);
  a32=(a31*a14);
  a11=(a11-a32);
  a32=(a15*a11);
  a20=(a30*a20);
  a33=(a31*a22);
  a20=(a20+a33);
  a16=(a16*a20);
  a32=(a32+a16);
  a16=(a11+a24);
  a16=casadi_sq(a16);
  a15=(a20+a15);
  a15=casadi_sq(a15);
  a16=(a16+a15);
  a10=(a30*a10);
  a15=(a31*a08);
  a10=(a10+a15);
  a15=-PMPM_R(6.1232339957367663e-18);
  a33=(a10+a15);
  a33=casadi_sq(a33);
  a16=(a16+a33);
  a16=pmpm_sqrt(a16);
  a32=(a32/a16);
  a08=(a32*a08);
  a31=(a31*a11);
  a24=(a24*a10);
  a31=(a31+a24);
  a31=(a31/a16);
  a22=(a31*a22);
  a08=(a08+a22);
  a30=(a30*a10);
  a15=(a15*a20);
  a30=(a30+a15);
  a30=(a30/a16);
  a30=(a30*a14);
  a08=(a08-a30);
  a30=(a21*a08);
  a31=(a31*a18);
  a32=(a32*a17);
  a31=(a31-a32);
  a32=(a13*a31);
  a06=(a06+a32);
  a17=(a06*a25);
  a30=(a30-a17);
  a32=(a32-a12);
  a12=(a32*a23);
  a30=(a30+a12);
  a19=(a19/a30);
  a19=(a04*a19);
  a21=(a21/a30);
  a12=arg[6][3];
  a17=(-a12);
  a18=PMPM_R(5.0000000000000001e-03);
  a14=arg[3][0];
  a15=(a18*a14);
  a20=arg[5][0];
  a15=(a15+a20);
  a20=-PMPM_R(5.0000000000000001e-03);
  a10=(a20*a09);
  a15=(a15+a10);
  a15=casadi_fmax(a17,a15);
  a15=casadi_fmin(a12,a15);
  a10=arg[6][1];
  a22=(a15*a10);
  a14=(a14-a09);
  a09=arg[6][0];
  a14=(a14*a09);
  a22=(a22+a14);
  a14=arg[4][0];
  a24=arg[1][0];
  a14=(a14-a24);
  a24=arg[6][2];
  a14=(a14*a24);
  a22=(a22+a14);
  a21=(a21*a22);
  a19=(a19+a21);
  a28=(a28*a23);
  a21=(a13*a25);
  a14=(a28+a21);
  a14=(a14/a30);
  a11=arg[3][1];
  a18=(a18*a11);
  a33=arg[5][1];
  a18=(a18+a33);
  a20=(a20*a07);
  a18=(a18+a20);
  a17=casadi_fmax(a17,a18);
  a12=casadi_fmin(a12,a17);
  a10=(a12*a10);
  a11=(a11-a07);
  a11=(a11*a09);
  a10=(a10+a11);
  a11=arg[4][1];
  a09=arg[1][1];
  a11=(a11-a09);
  a11=(a11*a24);
  a10=(a10+a11);
  a14=(a14*a10);
  a19=(a19-a14);
  a14=PMPM_R(8473.);
  a11=PMPM_R(3.3333333333333335e+00);
  a24=PMPM_R(3.5999999999999999e-01);
  a16=(a24-a16);
  a09=(a11*a16);
  a07=casadi_sq(a09);
  a07=(a14*a07);
  a17=-PMPM_R(2.9500000000000000e+01);
  a07=(a07+a17);
  a18=-PMPM_R(10440.);
  a16=(a18*a16);
  a07=(a07+a16);
  a19=(a19-a07);
  a16=PMPM_R(4.2700000000000004e-03);
  a09=(a00-a09);
  a09=casadi_sq(a09);
  a09=(a16*a09);
  a20=-PMPM_R(1.6999999999999999e-03);
  a09=(a09+a20);
  a19=(a19/a09);
  a19=casadi_fmax(a01,a19);
  a19=casadi_fmin(a03,a19);
  a33=(a02-a19);
  a34=arg[6][4];
  a35=(a33*a34);
  a36=(-a35);
  a36=casadi_fmax(a01,a36);
  a36=casadi_fmin(a00,a36);
  res[0][0]=a36;
  a37=arg[2][1];
  a38=(a31*a23);
  a39=(a08*a29);
  a38=(a38-a39);
  a38=(a38/a30);
  a38=(a04*a38);
  a06=(a06/a30);
  a06=(a06*a22);
  a38=(a38-a06);
  a06=(a13*a08);
  a28=(a28+a06);
  a28=(a28/a30);
  a28=(a28*a10);
  a38=(a38+a28);
  a05=(a24-a05);
  a28=(a11*a05);
  a39=casadi_sq(a28);
  a39=(a14*a39);
  a39=(a39+a17);
  a05=(a18*a05);
  a39=(a39+a05);
  a38=(a38-a39);
  a28=(a00-a28);
  a28=casadi_sq(a28);
  a28=(a16*a28);
  a28=(a28+a20);
  a38=(a38/a28);
  a38=casadi_fmax(a01,a38);
  a38=casadi_fmin(a03,a38);
  a05=(a37-a38);
  a40=(a05*a34);
  a41=(-a40);
  a41=casadi_fmax(a01,a41);
  a41=casadi_fmin(a00,a41);
  res[0][1]=a41;
  a42=arg[2][2];
  a43=(a08*a26);
  a44=(a31*a25);
  a43=(a43-a44);
  a43=(a43/a30);
  a04=(a04*a43);
  a32=(a32/a30);
  a32=(a32*a22);
  a04=(a04+a32);
  a21=(a21-a06);
  a21=(a21/a30);
  a21=(a21*a10);
  a04=(a04+a21);
  a24=(a24-a27);
  a11=(a11*a24);
  a27=casadi_sq(a11);
  a14=(a14*a27);
  a14=(a14+a17);
  a18=(a18*a24);
  a14=(a14+a18);
  a04=(a04-a14);
  a11=(a00-a11);
  a11=casadi_sq(a11);
  a16=(a16*a11);
  a16=(a16+a20);
  a04=(a04/a16);
  a04=casadi_fmax(a01,a04);
  a03=casadi_fmin(a03,a04);
  a04=(a42-a03);
  a34=(a04*a34);
  a20=(-a34);
  a20=casadi_fmax(a01,a20);
  a20=casadi_fmin(a00,a20);
  res[0][2]=a20;
  a35=casadi_fmax(a01,a35);
  a35=casadi_fmin(a00,a35);
  res[1][0]=a35;
  a40=casadi_fmax(a01,a40);
  a40=casadi_fmin(a00,a40);
  res[1][1]=a40;
  a34=casadi_fmax(a01,a34);
  a34=casadi_fmin(a00,a34);
  res[1][2]=a34;
  res[2][0]=a15;
  res[2][1]=a12;
  res[3][0]=a19;
  res[3][1]=a38;
  res[3][2]=a03;
  a09=(a09*a02);
  a03=(a07+a09);
  a08=(a08*a03);
  a28=(a28*a37);
  a38=(a39+a28);
  a25=(a25*a38);
  a08=(a08+a25);
  a16=(a16*a42);
  a25=(a14+a16);
  a23=(a23*a25);
  a08=(a08+a23);
  res[4][0]=a08;
  a31=(a31*a03);
  a26=(a26*a38);
  a31=(a31+a26);
  a29=(a29*a25);
  a31=(a31+a29);
  res[4][1]=a31;
  a07=(a13*a07);
  a39=(a13*a39);
  a07=(a07+a39);
  a14=(a13*a14);
  a07=(a07+a14);
  a09=(a13*a09);
  a07=(a07+a09);
  a28=(a13*a28);
  a07=(a07+a28);
  a13=(a13*a16);
  a07=(a07+a13);
  res[4][2]=a07;
  a07=PMPM_R(4.1169409423049810e-06);
  a13=PMPM_R(1.7521702631525972e-07);
  a16=PMPM_R(5.2828178771717416e-01);
  a33=(a33<a01);
  a28=PMPM_R(101325.);
  a02=(a28+a02);
  a09=(a33?a02:0);
  a14=(!a33);
  a39=(a14?a28:0);
  a09=(a09+a39);
  a39=PMPM_R(581325.);
  a33=(a33?a39:0);
  a14=(a14?a02:0);
  a33=(a33+a14);
  a09=(a09/a33);
  a09=casadi_fmax(a16,a09);
  a09=casadi_fmin(a00,a09);
  a14=PMPM_R(7.1428571428571430e-01);
  a02=pmpm_pow(a09,a14);
  a09=(a09/a02);
  a09=(a00-a09);
  a09=pmpm_sqrt(a09);
  a31=PMPM_R(1.5617376188860607e-01);
  a02=(a31*a02);
  a09=(a09*a02);
  a09=(a13*a09);
  a09=(a09*a33);
  a09=casadi_fmax(a07,a09);
  a36=(a36-a35);
  a09=(a09*a36);
  res[5][0]=a09;
  a05=(a05<a01);
  a37=(a28+a37);
  a09=(a05?a37:0);
  a36=(!a05);
  a35=(a36?a28:0);
  a09=(a09+a35);
  a05=(a05?a39:0);
  a36=(a36?a37:0);
  a05=(a05+a36);
  a09=(a09/a05);
  a09=casadi_fmax(a16,a09);
  a09=casadi_fmin(a00,a09);
  a36=pmpm_pow(a09,a14);
  a09=(a09/a36);
  a09=(a00-a09);
  a09=pmpm_sqrt(a09);
  a36=(a31*a36);
  a09=(a09*a36);
  a09=(a13*a09);
  a09=(a09*a05);
  a09=casadi_fmax(a07,a09);
  a41=(a41-a40);
  a09=(a09*a41);
  res[5][1]=a09;
  a04=(a04<a01);
  a42=(a28+a42);
  a01=(a04?a42:0);
  a09=(!a04);
  a28=(a09?a28:0);
  a01=(a01+a28);
  a04=(a04?a39:0);
  a09=(a09?a42:0);
  a04=(a04+a09);
  a01=(a01/a04);
  a16=casadi_fmax(a16,a01);
  a16=casadi_fmin(a00,a16);
  a14=pmpm_pow(a16,a14);
  a16=(a16/a14);
  a00=(a00-a16);
  a00=pmpm_sqrt(a00);
  a31=(a31*a14);
  a00=(a00*a31);
  a13=(a13*a00);
  a13=(a13*a04);
  a07=casadi_fmax(a07,a13);
  a20=(a20-a34);
  a07=(a07*a20);
  res[5][2]=a07;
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
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158;
  a000=arg[0][3];
  res[0][0]=a000;
  a001=arg[0][4];
  res[0][1]=a001;
  a002=arg[0][5];
  res[0][2]=a002;
  a003=PMPM_R(6.1232339957367663e-18);
  a004=PMPM_R(1.0000000000000001e-01);
  a005=arg[0][1];
  a006=pmpm_cos(a005);
  a007=arg[0][0];
  a008=pmpm_sin(a007);
  a009=(a006*a008);
  a010=(a004*a009);
  a005=pmpm_sin(a005);
  a011=(a003*a005);
  a010=(a010-a011);
  a011=(a003*a010);
  a012=PMPM_R(3.3000000000000002e-01);
  a013=arg[0][2];
  a014=pmpm_cos(a013);
  a015=(a014*a008);
  a016=(a015*a005);
  a007=pmpm_cos(a007);
  a013=pmpm_sin(a013);
  a017=(a007*a013);
  a016=(a016-a017);
  a018=(a004*a016);
  a019=(a006*a014);
  a020=(a003*a019);
  a018=(a018+a020);
  a020=(a012*a018);
  a011=(a011+a020);
  a020=(a010+a012);
  a021=casadi_sq(a020);
  a022=(a014*a007);
  a023=(a013*a008);
  a024=(a023*a005);
  a024=(a022+a024);
  a025=(a004*a024);
  a026=(a006*a013);
  a027=(a003*a026);
  a025=(a025+a027);
  a027=-PMPM_R(1.0000000000000001e-01);
  a028=(a025+a027);
  a029=casadi_sq(a028);
  a021=(a021+a029);
  a029=-PMPM_R(6.1232339957367663e-18);
  a030=(a018+a029);
  a031=casadi_sq(a030);
  a021=(a021+a031);
  a031=pmpm_sqrt(a021);
  a032=(a011/a031);
  a033=(a032*a014);
  a010=(a027*a010);
  a034=-PMPM_R(3.3000000000000002e-01);
  a035=(a034*a025);
  a010=(a010+a035);
  a035=(a010/a031);
  a036=(a035*a013);
  a033=(a033-a036);
  a036=casadi_sq(a033);
  a037=arg[3][17];
  a038=(a004*a037);
  a036=(a036*a038);
  a039=PMPM_R(2.9999999999999999e-02);
  a040=arg[3][0];
  a039=(a039*a040);
  a041=casadi_sq(a007);
  a041=(a039*a041);
  a036=(a036+a041);
  a041=-PMPM_R(5.0000000000000017e-02);
  a042=(a041*a016);
  a043=-PMPM_R(8.6602540378443865e-02);
  a044=(a043*a019);
  a042=(a042+a044);
  a044=(a012*a042);
  a045=(a041*a009);
  a046=(a043*a005);
  a045=(a045-a046);
  a046=(a043*a045);
  a044=(a044+a046);
  a046=(a041*a024);
  a047=(a043*a026);
  a046=(a046+a047);
  a047=PMPM_R(5.0000000000000017e-02);
  a048=(a046+a047);
  a049=casadi_sq(a048);
  a050=PMPM_R(8.6602540378443865e-02);
  a051=(a042+a050);
  a052=casadi_sq(a051);
  a049=(a049+a052);
  a052=(a045+a012);
  a053=casadi_sq(a052);
  a049=(a049+a053);
  a053=pmpm_sqrt(a049);
  a054=(a044/a053);
  a055=(a054*a014);
  a045=(a047*a045);
  a056=(a034*a046);
  a045=(a045+a056);
  a056=(a045/a053);
  a057=(a056*a013);
  a055=(a055-a057);
  a057=casadi_sq(a055);
  a057=(a057*a038);
  a036=(a036+a057);
  a057=PMPM_R(8.6602540378443837e-02);
  a058=-PMPM_R(5.0000000000000044e-02);
  a059=(a058*a009);
  a060=(a057*a005);
  a059=(a059-a060);
  a060=(a057*a059);
  a061=(a058*a016);
  a062=(a057*a019);
  a061=(a061+a062);
  a062=(a012*a061);
  a060=(a060+a062);
  a062=(a058*a024);
  a063=(a057*a026);
  a062=(a062+a063);
  a063=PMPM_R(5.0000000000000044e-02);
  a064=(a062+a063);
  a065=casadi_sq(a064);
  a066=(a059+a012);
  a067=casadi_sq(a066);
  a065=(a065+a067);
  a067=-PMPM_R(8.6602540378443837e-02);
  a068=(a061+a067);
  a069=casadi_sq(a068);
  a065=(a065+a069);
  a069=pmpm_sqrt(a065);
  a070=(a060/a069);
  a071=(a070*a014);
  a059=(a063*a059);
  a034=(a034*a062);
  a059=(a059+a034);
  a034=(a059/a069);
  a072=(a034*a013);
  a071=(a071-a072);
  a072=casadi_sq(a071);
  a072=(a072*a038);
  a036=(a036+a072);
  a072=PMPM_R(2.0000000000000000e-02);
  a072=(a072*a040);
  a073=casadi_sq(a008);
  a073=(a072*a073);
  a036=(a036+a073);
  a073=(a004*a018);
  a029=(a029*a025);
  a073=(a073+a029);
  a029=(a073/a031);
  a074=casadi_sq(a029);
  a074=(a074*a038);
  a075=casadi_sq(a009);
  a075=(a039*a075);
  a076=casadi_sq(a005);
  a076=(a039*a076);
  a075=(a075+a076);
  a074=(a074+a075);
  a075=(a050*a046);
  a076=(a041*a042);
  a075=(a075+a076);
  a076=(a075/a053);
  a077=casadi_sq(a076);
  a077=(a077*a038);
  a074=(a074+a077);
  a067=(a067*a062);
  a077=(a058*a061);
  a067=(a067+a077);
  a077=(a067/a069);
  a078=casadi_sq(a077);
  a078=(a078*a038);
  a074=(a074+a078);
  a078=(a006*a007);
  a079=casadi_sq(a078);
  a079=(a072*a079);
  a074=(a074+a079);
  a079=(a036*a074);
  a080=(a033*a038);
  a081=(a080*a029);
  a082=(a039*a007);
  a083=(a009*a082);
  a084=(a072*a008);
  a085=(a078*a084);
  a083=(a083-a085);
  a081=(a081+a083);
  a083=(a055*a038);
  a085=(a083*a076);
  a081=(a081+a085);
  a085=(a071*a038);
  a086=(a085*a077);
  a081=(a081+a086);
  a086=casadi_sq(a081);
  a079=(a079-a086);
  a086=(a035*a019);
  a087=(a032*a026);
  a086=(a086+a087);
  a087=(a029*a005);
  a086=(a086-a087);
  a087=(a086*a038);
  a088=(a087*a029);
  a089=(a039*a005);
  a088=(a088-a089);
  a089=(a056*a019);
  a090=(a054*a026);
  a089=(a089+a090);
  a090=(a076*a005);
  a089=(a089-a090);
  a090=(a089*a038);
  a091=(a090*a076);
  a088=(a088+a091);
  a091=(a034*a019);
  a092=(a070*a026);
  a091=(a091+a092);
  a092=(a077*a005);
  a091=(a091-a092);
  a092=(a091*a038);
  a093=(a092*a077);
  a088=(a088+a093);
  a093=(a088*a081);
  a094=(a033*a087);
  a095=(a055*a090);
  a094=(a094+a095);
  a095=(a071*a092);
  a094=(a094+a095);
  a095=(a094*a074);
  a093=(a093-a095);
  a095=(a093*a094);
  a096=casadi_sq(a086);
  a096=(a096*a038);
  a096=(a096+a039);
  a097=casadi_sq(a089);
  a097=(a097*a038);
  a096=(a096+a097);
  a097=casadi_sq(a091);
  a097=(a097*a038);
  a096=(a096+a097);
  a097=(a079*a096);
  a095=(a095+a097);
  a097=(a094*a081);
  a098=(a088*a036);
  a097=(a097-a098);
  a098=(a097*a088);
  a095=(a095+a098);
  a079=(a079/a095);
  a098=PMPM_R(5.0000000000000000e-01);
  a099=PMPM_R(2.0000000000000001e-01);
  a099=(a099*a037);
  a037=(a086*a099);
  a100=(a012/a031);
  a022=(a022*a005);
  a023=(a023+a022);
  a022=(a004*a023);
  a101=(a100*a022);
  a030=(a030/a031);
  a102=(a030*a022);
  a028=(a028/a031);
  a017=(a017*a005);
  a017=(a017-a015);
  a015=(a004*a017);
  a103=(a028*a015);
  a102=(a102+a103);
  a020=(a020/a031);
  a103=(a004*a078);
  a104=(a020*a103);
  a102=(a102+a104);
  a102=(a102/a021);
  a104=(a102*a011);
  a101=(a101-a104);
  a104=(a003/a031);
  a105=(a104*a103);
  a101=(a101+a105);
  a105=(a101*a026);
  a106=(a102*a010);
  a107=(a100*a015);
  a106=(a106+a107);
  a107=(a004/a031);
  a103=(a107*a103);
  a106=(a106+a103);
  a103=(a106*a019);
  a105=(a105-a103);
  a022=(a107*a022);
  a102=(a102*a073);
  a022=(a022-a102);
  a015=(a104*a015);
  a022=(a022-a015);
  a015=(a022*a005);
  a105=(a105-a015);
  a015=(a037*a105);
  a102=(a089*a099);
  a103=(a047/a053);
  a108=(a041*a078);
  a109=(a103*a108);
  a051=(a051/a053);
  a110=(a041*a023);
  a111=(a051*a110);
  a048=(a048/a053);
  a112=(a041*a017);
  a113=(a048*a112);
  a111=(a111+a113);
  a052=(a052/a053);
  a113=(a052*a108);
  a111=(a111+a113);
  a111=(a111/a049);
  a113=(a111*a045);
  a109=(a109-a113);
  a113=(a012/a053);
  a114=(a113*a112);
  a109=(a109-a114);
  a114=(a109*a019);
  a115=(a113*a110);
  a116=(a111*a044);
  a115=(a115-a116);
  a050=(a050/a053);
  a108=(a050*a108);
  a115=(a115-a108);
  a108=(a115*a026);
  a114=(a114+a108);
  a112=(a050*a112);
  a111=(a111*a075);
  a112=(a112-a111);
  a110=(a103*a110);
  a112=(a112-a110);
  a110=(a112*a005);
  a114=(a114-a110);
  a110=(a102*a114);
  a015=(a015+a110);
  a110=(a091*a099);
  a111=(a063/a069);
  a108=(a058*a078);
  a116=(a111*a108);
  a068=(a068/a069);
  a117=(a058*a023);
  a118=(a068*a117);
  a064=(a064/a069);
  a119=(a058*a017);
  a120=(a064*a119);
  a118=(a118+a120);
  a066=(a066/a069);
  a120=(a066*a108);
  a118=(a118+a120);
  a118=(a118/a065);
  a120=(a118*a059);
  a116=(a116-a120);
  a012=(a012/a069);
  a120=(a012*a119);
  a116=(a116-a120);
  a120=(a116*a019);
  a121=(a012*a117);
  a122=(a118*a060);
  a121=(a121-a122);
  a122=(a057/a069);
  a108=(a122*a108);
  a121=(a121+a108);
  a108=(a121*a026);
  a120=(a120+a108);
  a118=(a118*a067);
  a119=(a122*a119);
  a118=(a118+a119);
  a117=(a111*a117);
  a118=(a118+a117);
  a117=(a118*a005);
  a120=(a120+a117);
  a117=(a110*a120);
  a015=(a015+a117);
  a117=casadi_sq(a000);
  a015=(a015*a117);
  a119=(a071*a099);
  a121=(a121*a014);
  a116=(a116*a013);
  a121=(a121-a116);
  a116=(a119*a121);
  a108=PMPM_R(4.0000000000000001e-02);
  a108=(a108*a040);
  a123=(a108*a008);
  a124=(a123*a007);
  a116=(a116+a124);
  a124=PMPM_R(5.9999999999999998e-02);
  a124=(a124*a040);
  a040=(a124*a007);
  a125=(a040*a008);
  a116=(a116-a125);
  a125=(a033*a099);
  a106=(a106*a013);
  a101=(a101*a014);
  a106=(a106+a101);
  a101=(a125*a106);
  a116=(a116+a101);
  a101=(a055*a099);
  a115=(a115*a014);
  a109=(a109*a013);
  a115=(a115-a109);
  a109=(a101*a115);
  a116=(a116+a109);
  a109=casadi_sq(a001);
  a116=(a116*a109);
  a015=(a015+a116);
  a116=(a029*a099);
  a126=(a116*a022);
  a127=(a009*a124);
  a128=(a127*a078);
  a126=(a126+a128);
  a128=(a076*a099);
  a129=(a128*a112);
  a126=(a126+a129);
  a099=(a077*a099);
  a129=(a099*a118);
  a126=(a126-a129);
  a108=(a078*a108);
  a129=(a108*a009);
  a126=(a126-a129);
  a129=casadi_sq(a002);
  a126=(a126*a129);
  a015=(a015+a126);
  a126=(a087*a106);
  a130=(a090*a115);
  a126=(a126+a130);
  a130=(a092*a121);
  a126=(a126+a130);
  a130=(a080*a105);
  a126=(a126+a130);
  a130=(a083*a114);
  a126=(a126+a130);
  a130=(a085*a120);
  a126=(a126+a130);
  a130=(PMPM_R(2.)*a000);
  a131=(a130*a001);
  a126=(a126*a131);
  a015=(a015+a126);
  a126=(a087*a022);
  a132=(a090*a112);
  a126=(a126+a132);
  a132=(a092*a118);
  a126=(a126-a132);
  a132=(a029*a038);
  a105=(a105*a132);
  a126=(a126+a105);
  a105=(a076*a038);
  a114=(a114*a105);
  a126=(a126+a114);
  a038=(a077*a038);
  a120=(a120*a038);
  a126=(a126+a120);
  a130=(a130*a002);
  a126=(a126*a130);
  a015=(a015+a126);
  a022=(a080*a022);
  a126=(a082*a078);
  a120=(a009*a039);
  a114=(a120*a008);
  a072=(a078*a072);
  a133=(a072*a007);
  a114=(a114+a133);
  a126=(a126-a114);
  a022=(a022+a126);
  a112=(a083*a112);
  a022=(a022+a112);
  a118=(a085*a118);
  a022=(a022-a118);
  a118=(a084*a009);
  a022=(a022+a118);
  a106=(a106*a132);
  a022=(a022+a106);
  a115=(a115*a105);
  a022=(a022+a115);
  a121=(a121*a038);
  a022=(a022+a121);
  a121=(PMPM_R(2.)*a001);
  a121=(a121*a002);
  a022=(a022*a121);
  a015=(a015+a022);
  a015=(a098*a015);
  a022=arg[2][0];
  a015=(a015-a022);
  a022=PMPM_R(8473.);
  a115=PMPM_R(3.3333333333333335e+00);
  a106=PMPM_R(3.5999999999999999e-01);
  a118=(a106-a031);
  a112=(a115*a118);
  a126=casadi_sq(a112);
  a126=(a022*a126);
  a114=-PMPM_R(2.9500000000000000e+01);
  a126=(a126+a114);
  a133=-PMPM_R(10440.);
  a118=(a133*a118);
  a126=(a126+a118);
  a118=arg[3][9];
  a126=(a126*a118);
  a134=arg[3][19];
  a135=arg[0][15];
  a136=(a134*a135);
  a126=(a126-a136);
  a136=(a086*a000);
  a137=(a029*a002);
  a136=(a136+a137);
  a137=(a033*a001);
  a136=(a136+a137);
  a137=arg[3][6];
  a138=(a136/a137);
  a138=pmpm_tanh(a138);
  a139=arg[3][5];
  a138=(a138*a139);
  a126=(a126-a138);
  a138=arg[3][7];
  a140=(a136*a138);
  a126=(a126-a140);
  a140=PMPM_R(4.2700000000000004e-03);
  a141=PMPM_R(1.);
  a112=(a141-a112);
  a142=casadi_sq(a112);
  a143=(a140*a142);
  a144=-PMPM_R(1.6999999999999999e-03);
  a143=(a143+a144);
  a145=arg[3][8];
  a143=(a143*a145);
  a146=arg[0][6];
  a143=(a143*a146);
  a126=(a126+a143);
  a086=(a126*a086);
  a015=(a015+a086);
  a086=(a106-a053);
  a143=(a115*a086);
  a147=casadi_sq(a143);
  a147=(a022*a147);
  a147=(a147+a114);
  a086=(a133*a086);
  a147=(a147+a086);
  a147=(a147*a118);
  a086=arg[0][16];
  a148=(a134*a086);
  a147=(a147-a148);
  a148=(a089*a000);
  a149=(a076*a002);
  a148=(a148+a149);
  a149=(a055*a001);
  a148=(a148+a149);
  a149=(a148/a137);
  a149=pmpm_tanh(a149);
  a149=(a149*a139);
  a147=(a147-a149);
  a149=(a148*a138);
  a147=(a147-a149);
  a143=(a141-a143);
  a149=casadi_sq(a143);
  a150=(a140*a149);
  a150=(a150+a144);
  a150=(a150*a145);
  a151=arg[0][7];
  a150=(a150*a151);
  a147=(a147+a150);
  a089=(a147*a089);
  a015=(a015+a089);
  a106=(a106-a069);
  a115=(a115*a106);
  a089=casadi_sq(a115);
  a022=(a022*a089);
  a022=(a022+a114);
  a133=(a133*a106);
  a022=(a022+a133);
  a022=(a022*a118);
  a118=arg[0][17];
  a134=(a134*a118);
  a022=(a022-a134);
  a134=(a091*a000);
  a133=(a077*a002);
  a134=(a134+a133);
  a133=(a071*a001);
  a134=(a134+a133);
  a137=(a134/a137);
  a137=pmpm_tanh(a137);
  a137=(a137*a139);
  a022=(a022-a137);
  a138=(a134*a138);
  a022=(a022-a138);
  a115=(a141-a115);
  a138=casadi_sq(a115);
  a140=(a140*a138);
  a140=(a140+a144);
  a140=(a140*a145);
  a145=arg[0][8];
  a140=(a140*a145);
  a022=(a022+a140);
  a091=(a022*a091);
  a015=(a015+a091);
  a091=(a019*a000);
  a140=(a013*a001);
  a091=(a091-a140);
  a140=arg[3][1];
  a091=(a091*a140);
  a140=(a091*a019);
  a015=(a015-a140);
  a140=(a026*a000);
  a144=(a014*a001);
  a140=(a140+a144);
  a144=arg[3][2];
  a140=(a140*a144);
  a144=(a140*a026);
  a015=(a015-a144);
  a144=(a005*a000);
  a144=(a002-a144);
  a137=arg[3][3];
  a144=(a144*a137);
  a137=(a144*a005);
  a015=(a015+a137);
  a078=(a078*a000);
  a137=(a005*a008);
  a139=(a137*a001);
  a078=(a078-a139);
  a139=(a004*a078);
  a133=(a006*a001);
  a106=(a003*a133);
  a139=(a139-a106);
  a031=(a139/a031);
  a027=(a027*a031);
  a023=(a023*a000);
  a024=(a024*a002);
  a023=(a023-a024);
  a024=(a019*a008);
  a106=(a024*a001);
  a023=(a023+a106);
  a106=(a004*a023);
  a114=(a014*a005);
  a089=(a114*a001);
  a150=(a026*a002);
  a089=(a089+a150);
  a150=(a003*a089);
  a106=(a106-a150);
  a150=(a106*a030);
  a017=(a017*a000);
  a152=(a026*a008);
  a153=(a152*a001);
  a017=(a017+a153);
  a016=(a016*a002);
  a017=(a017+a016);
  a016=(a004*a017);
  a153=(a019*a002);
  a154=(a013*a005);
  a155=(a154*a001);
  a153=(a153-a155);
  a155=(a003*a153);
  a016=(a016+a155);
  a155=(a016*a028);
  a150=(a150+a155);
  a139=(a020*a139);
  a150=(a150+a139);
  a150=(a150/a021);
  a139=(a150*a010);
  a027=(a027-a139);
  a139=(a016*a100);
  a027=(a027-a139);
  a139=(a027*a019);
  a155=(a106*a100);
  a031=(a003*a031);
  a155=(a155+a031);
  a031=(a150*a011);
  a155=(a155-a031);
  a031=(a155*a026);
  a139=(a139+a031);
  a106=(a106*a107);
  a150=(a150*a073);
  a106=(a106-a150);
  a016=(a016*a104);
  a106=(a106-a016);
  a016=(a106*a005);
  a139=(a139-a016);
  a016=(a035*a089);
  a139=(a139-a016);
  a016=(a032*a153);
  a139=(a139+a016);
  a016=(a029*a133);
  a139=(a139-a016);
  a016=(a139*a037);
  a150=(a041*a078);
  a031=(a043*a133);
  a150=(a150-a031);
  a053=(a150/a053);
  a047=(a047*a053);
  a031=(a041*a023);
  a156=(a043*a089);
  a031=(a031-a156);
  a156=(a031*a051);
  a157=(a041*a017);
  a158=(a043*a153);
  a157=(a157+a158);
  a158=(a157*a048);
  a156=(a156+a158);
  a150=(a052*a150);
  a156=(a156+a150);
  a156=(a156/a049);
  a150=(a156*a045);
  a047=(a047-a150);
  a150=(a157*a113);
  a047=(a047-a150);
  a150=(a047*a019);
  a158=(a031*a113);
  a053=(a043*a053);
  a158=(a158+a053);
  a053=(a156*a044);
  a158=(a158-a053);
  a053=(a158*a026);
  a150=(a150+a053);
  a157=(a157*a050);
  a156=(a156*a075);
  a157=(a157-a156);
  a031=(a031*a103);
  a157=(a157-a031);
  a031=(a157*a005);
  a150=(a150-a031);
  a031=(a056*a089);
  a150=(a150-a031);
  a031=(a054*a153);
  a150=(a150+a031);
  a031=(a076*a133);
  a150=(a150-a031);
  a031=(a150*a102);
  a016=(a016+a031);
  a031=(a058*a078);
  a156=(a057*a133);
  a031=(a031-a156);
  a069=(a031/a069);
  a063=(a063*a069);
  a023=(a058*a023);
  a156=(a057*a089);
  a023=(a023-a156);
  a156=(a023*a068);
  a017=(a058*a017);
  a053=(a057*a153);
  a017=(a017+a053);
  a053=(a017*a064);
  a156=(a156+a053);
  a031=(a066*a031);
  a156=(a156+a031);
  a156=(a156/a065);
  a031=(a156*a059);
  a063=(a063-a031);
  a031=(a017*a012);
  a063=(a063-a031);
  a031=(a063*a019);
  a053=(a023*a012);
  a069=(a057*a069);
  a053=(a053+a069);
  a069=(a156*a060);
  a053=(a053-a069);
  a069=(a053*a026);
  a031=(a031+a069);
  a156=(a156*a067);
  a023=(a023*a111);
  a156=(a156+a023);
  a017=(a017*a122);
  a156=(a156+a017);
  a017=(a156*a005);
  a031=(a031+a017);
  a089=(a034*a089);
  a031=(a031-a089);
  a153=(a070*a153);
  a031=(a031+a153);
  a153=(a077*a133);
  a031=(a031-a153);
  a153=(a031*a110);
  a016=(a016+a153);
  a016=(a016*a000);
  a015=(a015-a016);
  a016=(a139*a080);
  a155=(a155*a014);
  a027=(a027*a013);
  a155=(a155-a027);
  a027=(a014*a002);
  a153=(a035*a027);
  a155=(a155-a153);
  a153=(a013*a002);
  a089=(a032*a153);
  a155=(a155-a089);
  a089=(a155*a087);
  a016=(a016+a089);
  a089=(a150*a083);
  a016=(a016+a089);
  a158=(a158*a014);
  a047=(a047*a013);
  a158=(a158-a047);
  a047=(a056*a027);
  a158=(a158-a047);
  a047=(a054*a153);
  a158=(a158-a047);
  a047=(a158*a090);
  a016=(a016+a047);
  a047=(a031*a085);
  a016=(a016+a047);
  a053=(a053*a014);
  a063=(a063*a013);
  a053=(a053-a063);
  a027=(a034*a027);
  a053=(a053-a027);
  a153=(a070*a153);
  a053=(a053-a153);
  a153=(a053*a092);
  a016=(a016+a153);
  a153=(a016*a001);
  a015=(a015-a153);
  a153=(a106*a087);
  a027=(a133*a039);
  a153=(a153-a027);
  a027=(a157*a090);
  a153=(a153+a027);
  a027=(a156*a092);
  a153=(a153-a027);
  a139=(a139*a132);
  a153=(a153+a139);
  a150=(a150*a105);
  a153=(a153+a150);
  a031=(a031*a038);
  a153=(a153+a031);
  a031=(a153*a002);
  a015=(a015-a031);
  a031=arg[3][4];
  a150=(a009*a031);
  a015=(a015+a150);
  a079=(a079*a015);
  a093=(a093/a095);
  a150=(a004*a137);
  a139=(a003*a006);
  a150=(a150+a139);
  a139=(a107*a150);
  a027=(a004*a024);
  a063=(a003*a114);
  a027=(a027-a063);
  a063=(a030*a027);
  a004=(a004*a152);
  a003=(a003*a154);
  a004=(a004-a003);
  a003=(a028*a004);
  a063=(a063+a003);
  a020=(a020*a150);
  a063=(a063-a020);
  a063=(a063/a021);
  a020=(a063*a010);
  a003=(a100*a004);
  a020=(a020+a003);
  a139=(a139-a020);
  a020=(a139*a019);
  a003=(a100*a027);
  a047=(a063*a011);
  a003=(a003-a047);
  a150=(a104*a150);
  a003=(a003-a150);
  a150=(a003*a026);
  a020=(a020+a150);
  a027=(a107*a027);
  a063=(a063*a073);
  a027=(a027-a063);
  a004=(a104*a004);
  a027=(a027-a004);
  a004=(a027*a005);
  a020=(a020-a004);
  a004=(a035*a114);
  a020=(a020-a004);
  a004=(a032*a154);
  a020=(a020-a004);
  a004=(a029*a006);
  a020=(a020-a004);
  a004=(a037*a020);
  a063=(a041*a024);
  a150=(a043*a114);
  a063=(a063-a150);
  a150=(a113*a063);
  a047=(a051*a063);
  a089=(a041*a152);
  a017=(a043*a154);
  a089=(a089-a017);
  a017=(a048*a089);
  a047=(a047+a017);
  a041=(a041*a137);
  a043=(a043*a006);
  a041=(a041+a043);
  a052=(a052*a041);
  a047=(a047-a052);
  a047=(a047/a049);
  a052=(a047*a044);
  a150=(a150-a052);
  a052=(a050*a041);
  a150=(a150+a052);
  a052=(a150*a026);
  a043=(a047*a045);
  a041=(a103*a041);
  a043=(a043+a041);
  a041=(a113*a089);
  a043=(a043+a041);
  a041=(a043*a019);
  a052=(a052-a041);
  a089=(a050*a089);
  a047=(a047*a075);
  a089=(a089-a047);
  a063=(a103*a063);
  a089=(a089-a063);
  a063=(a089*a005);
  a052=(a052-a063);
  a063=(a056*a114);
  a052=(a052-a063);
  a063=(a054*a154);
  a052=(a052-a063);
  a063=(a076*a006);
  a052=(a052-a063);
  a063=(a102*a052);
  a004=(a004+a063);
  a024=(a058*a024);
  a063=(a057*a114);
  a024=(a024-a063);
  a063=(a012*a024);
  a047=(a068*a024);
  a152=(a058*a152);
  a041=(a057*a154);
  a152=(a152-a041);
  a041=(a064*a152);
  a047=(a047+a041);
  a057=(a057*a006);
  a058=(a058*a137);
  a057=(a057+a058);
  a066=(a066*a057);
  a047=(a047-a066);
  a047=(a047/a065);
  a066=(a047*a060);
  a063=(a063-a066);
  a066=(a122*a057);
  a063=(a063-a066);
  a066=(a063*a026);
  a058=(a047*a059);
  a057=(a111*a057);
  a058=(a058+a057);
  a057=(a012*a152);
  a058=(a058+a057);
  a057=(a058*a019);
  a066=(a066-a057);
  a047=(a047*a067);
  a152=(a122*a152);
  a047=(a047+a152);
  a024=(a111*a024);
  a047=(a047+a024);
  a024=(a047*a005);
  a066=(a066+a024);
  a114=(a034*a114);
  a066=(a066-a114);
  a154=(a070*a154);
  a066=(a066-a154);
  a154=(a077*a006);
  a066=(a066-a154);
  a154=(a110*a066);
  a004=(a004+a154);
  a004=(a004*a117);
  a058=(a058*a013);
  a063=(a063*a014);
  a058=(a058+a063);
  a063=(a119*a058);
  a003=(a003*a014);
  a139=(a139*a013);
  a003=(a003-a139);
  a139=(a125*a003);
  a063=(a063+a139);
  a043=(a043*a013);
  a150=(a150*a014);
  a043=(a043+a150);
  a150=(a101*a043);
  a063=(a063+a150);
  a063=(a063*a109);
  a004=(a004+a063);
  a063=(a116*a027);
  a124=(a124*a005);
  a150=(a124*a006);
  a139=(a127*a137);
  a150=(a150-a139);
  a063=(a063+a150);
  a150=(a128*a089);
  a063=(a063+a150);
  a150=(a099*a047);
  a063=(a063-a150);
  a150=(a007*a005);
  a139=(a108*a150);
  a063=(a063-a139);
  a063=(a063*a129);
  a004=(a004+a063);
  a063=(a087*a003);
  a139=(a090*a043);
  a063=(a063+a139);
  a139=(a092*a058);
  a063=(a063+a139);
  a139=(a080*a020);
  a063=(a063+a139);
  a139=(a083*a052);
  a063=(a063+a139);
  a139=(a085*a066);
  a063=(a063+a139);
  a063=(a063*a131);
  a004=(a004+a063);
  a063=(a087*a027);
  a039=(a039*a006);
  a063=(a063-a039);
  a039=(a090*a089);
  a063=(a063+a039);
  a039=(a092*a047);
  a063=(a063-a039);
  a020=(a020*a132);
  a063=(a063+a020);
  a052=(a052*a105);
  a063=(a063+a052);
  a066=(a066*a038);
  a063=(a063+a066);
  a063=(a063*a130);
  a004=(a004+a063);
  a027=(a080*a027);
  a137=(a082*a137);
  a027=(a027-a137);
  a089=(a083*a089);
  a027=(a027+a089);
  a047=(a085*a047);
  a027=(a027-a047);
  a047=(a084*a150);
  a027=(a027+a047);
  a003=(a003*a132);
  a027=(a027+a003);
  a043=(a043*a105);
  a027=(a027+a043);
  a058=(a058*a038);
  a027=(a027+a058);
  a027=(a027*a121);
  a004=(a004+a027);
  a004=(a098*a004);
  a027=arg[2][1];
  a004=(a004-a027);
  a033=(a126*a033);
  a004=(a004+a033);
  a055=(a147*a055);
  a004=(a004+a055);
  a071=(a022*a071);
  a004=(a004+a071);
  a091=(a091*a013);
  a004=(a004+a091);
  a140=(a140*a014);
  a004=(a004-a140);
  a016=(a016*a000);
  a004=(a004-a016);
  a016=(a155*a125);
  a007=(a007*a000);
  a123=(a007*a123);
  a008=(a008*a000);
  a040=(a008*a040);
  a123=(a123-a040);
  a016=(a016+a123);
  a123=(a158*a101);
  a016=(a016+a123);
  a123=(a053*a119);
  a016=(a016+a123);
  a016=(a016*a001);
  a004=(a004-a016);
  a016=(a106*a080);
  a082=(a078*a082);
  a120=(a120*a008);
  a082=(a082-a120);
  a072=(a072*a007);
  a082=(a082-a072);
  a072=(a150*a001);
  a009=(a009*a000);
  a072=(a072+a009);
  a084=(a072*a084);
  a082=(a082+a084);
  a016=(a016+a082);
  a082=(a157*a083);
  a016=(a016+a082);
  a082=(a156*a085);
  a016=(a016-a082);
  a155=(a155*a132);
  a016=(a016+a155);
  a158=(a158*a105);
  a016=(a016+a158);
  a053=(a053*a038);
  a016=(a016+a053);
  a053=(a016*a002);
  a004=(a004-a053);
  a150=(a150*a031);
  a004=(a004+a150);
  a150=(a093*a004);
  a079=(a079+a150);
  a097=(a097/a095);
  a028=(a028*a018);
  a030=(a030*a025);
  a028=(a028-a030);
  a028=(a028/a021);
  a073=(a028*a073);
  a107=(a107*a025);
  a073=(a073+a107);
  a104=(a104*a018);
  a073=(a073+a104);
  a104=(a073*a005);
  a010=(a028*a010);
  a018=(a100*a018);
  a010=(a010+a018);
  a018=(a010*a019);
  a028=(a028*a011);
  a100=(a100*a025);
  a028=(a028+a100);
  a100=(a028*a026);
  a018=(a018+a100);
  a104=(a104-a018);
  a018=(a035*a026);
  a104=(a104-a018);
  a018=(a032*a019);
  a104=(a104+a018);
  a037=(a037*a104);
  a018=(a054*a019);
  a048=(a048*a042);
  a051=(a051*a046);
  a048=(a048-a051);
  a048=(a048/a049);
  a045=(a048*a045);
  a049=(a113*a042);
  a045=(a045+a049);
  a049=(a045*a019);
  a044=(a048*a044);
  a113=(a113*a046);
  a044=(a044+a113);
  a113=(a044*a026);
  a049=(a049+a113);
  a050=(a050*a042);
  a048=(a048*a075);
  a050=(a050-a048);
  a103=(a103*a046);
  a050=(a050+a103);
  a103=(a050*a005);
  a049=(a049+a103);
  a103=(a056*a026);
  a049=(a049+a103);
  a018=(a018-a049);
  a102=(a102*a018);
  a037=(a037+a102);
  a102=(a070*a019);
  a064=(a064*a061);
  a068=(a068*a062);
  a064=(a064-a068);
  a064=(a064/a065);
  a059=(a064*a059);
  a065=(a012*a061);
  a059=(a059+a065);
  a019=(a059*a019);
  a060=(a064*a060);
  a012=(a012*a062);
  a060=(a060+a012);
  a012=(a060*a026);
  a019=(a019+a012);
  a111=(a111*a062);
  a064=(a064*a067);
  a122=(a122*a061);
  a064=(a064+a122);
  a111=(a111-a064);
  a005=(a111*a005);
  a019=(a019+a005);
  a026=(a034*a026);
  a019=(a019+a026);
  a102=(a102-a019);
  a110=(a110*a102);
  a037=(a037+a110);
  a037=(a037*a117);
  a059=(a059*a013);
  a060=(a060*a014);
  a059=(a059-a060);
  a034=(a034*a014);
  a059=(a059-a034);
  a070=(a070*a013);
  a059=(a059-a070);
  a119=(a119*a059);
  a010=(a010*a013);
  a028=(a028*a014);
  a010=(a010-a028);
  a035=(a035*a014);
  a010=(a010-a035);
  a032=(a032*a013);
  a010=(a010-a032);
  a125=(a125*a010);
  a119=(a119+a125);
  a045=(a045*a013);
  a044=(a044*a014);
  a045=(a045-a044);
  a056=(a056*a014);
  a045=(a045-a056);
  a054=(a054*a013);
  a045=(a045-a054);
  a101=(a101*a045);
  a119=(a119+a101);
  a119=(a119*a109);
  a037=(a037+a119);
  a119=(a128*a050);
  a109=(a116*a073);
  a119=(a119-a109);
  a109=(a099*a111);
  a119=(a119+a109);
  a119=(a119*a129);
  a037=(a037+a119);
  a119=(a087*a010);
  a129=(a090*a045);
  a119=(a119+a129);
  a129=(a092*a059);
  a119=(a119+a129);
  a129=(a080*a104);
  a119=(a119+a129);
  a129=(a083*a018);
  a119=(a119+a129);
  a129=(a085*a102);
  a119=(a119+a129);
  a119=(a119*a131);
  a037=(a037+a119);
  a090=(a090*a050);
  a087=(a087*a073);
  a090=(a090-a087);
  a092=(a092*a111);
  a090=(a090+a092);
  a104=(a104*a132);
  a090=(a090+a104);
  a018=(a018*a105);
  a090=(a090+a018);
  a102=(a102*a038);
  a090=(a090+a102);
  a090=(a090*a130);
  a037=(a037+a090);
  a083=(a083*a050);
  a080=(a080*a073);
  a083=(a083-a080);
  a085=(a085*a111);
  a083=(a083+a085);
  a010=(a010*a132);
  a083=(a083+a010);
  a045=(a045*a105);
  a083=(a083+a045);
  a059=(a059*a038);
  a083=(a083+a059);
  a083=(a083*a121);
  a037=(a037+a083);
  a098=(a098*a037);
  a098=(a098-a144);
  a144=arg[2][2];
  a098=(a098-a144);
  a126=(a126*a029);
  a098=(a098+a126);
  a147=(a147*a076);
  a098=(a098+a147);
  a022=(a022*a077);
  a098=(a098+a022);
  a153=(a153*a000);
  a098=(a098-a153);
  a016=(a016*a001);
  a098=(a098-a016);
  a106=(a106*a116);
  a078=(a078*a127);
  a133=(a133*a124);
  a078=(a078+a133);
  a072=(a072*a108);
  a078=(a078-a072);
  a106=(a106+a078);
  a157=(a157*a128);
  a106=(a106+a157);
  a156=(a156*a099);
  a106=(a106-a156);
  a106=(a106*a002);
  a098=(a098-a106);
  a106=(a097*a098);
  a079=(a079+a106);
  res[0][3]=a079;
  a093=(a093*a015);
  a074=(a096*a074);
  a079=casadi_sq(a088);
  a074=(a074-a079);
  a074=(a074/a095);
  a074=(a074*a004);
  a093=(a093+a074);
  a088=(a094*a088);
  a081=(a096*a081);
  a088=(a088-a081);
  a088=(a088/a095);
  a081=(a088*a098);
  a093=(a093+a081);
  res[0][4]=a093;
  a097=(a097*a015);
  a088=(a088*a004);
  a097=(a097+a088);
  a096=(a096*a036);
  a094=casadi_sq(a094);
  a096=(a096-a094);
  a096=(a096/a095);
  a096=(a096*a098);
  a097=(a097+a096);
  res[0][5]=a097;
  a097=PMPM_R(5.2828178771717416e-01);
  a096=PMPM_R(101325.);
  a146=(a096+a146);
  a098=PMPM_R(581325.);
  a095=arg[0][18];
  a098=(a098-a095);
  a094=casadi_fmin(a146,a098);
  a036=casadi_fmax(a146,a098);
  a094=(a094/a036);
  a094=casadi_fmax(a097,a094);
  a094=casadi_fmin(a141,a094);
  a088=PMPM_R(7.1428571428571430e-01);
  a004=pmpm_pow(a094,a088);
  a094=(a094/a004);
  a094=(a141-a094);
  a094=pmpm_sqrt(a094);
  a015=PMPM_R(1.5617376188860607e-01);
  a004=(a015*a004);
  a094=(a094*a004);
  a094=(a094*a036);
  a036=(a146<=a098);
  a004=(a036?a141:0);
  a036=(!a036);
  a093=-PMPM_R(1.);
  a036=(a036?a093:0);
  a004=(a004+a036);
  a094=(a094*a004);
  a004=PMPM_R(3.0000000000000001e-06);
  a036=arg[3][14];
  a004=(a004*a036);
  a036=arg[3][16];
  a081=pmpm_sqrt(a036);
  a004=(a004/a081);
  a094=(a094*a004);
  a081=arg[0][9];
  a094=(a094*a081);
  a074=arg[3][10];
  a079=(a094*a074);
  a106=casadi_fmin(a096,a146);
  a002=casadi_fmax(a096,a146);
  a106=(a106/a002);
  a106=casadi_fmax(a097,a106);
  a106=casadi_fmin(a141,a106);
  a156=pmpm_pow(a106,a088);
  a106=(a106/a156);
  a106=(a141-a106);
  a106=pmpm_sqrt(a106);
  a156=(a015*a156);
  a106=(a106*a156);
  a106=(a106*a002);
  a002=(a096<=a146);
  a156=(a002?a141:0);
  a002=(!a002);
  a002=(a002?a093:0);
  a156=(a156+a002);
  a106=(a106*a156);
  a106=(a106*a004);
  a156=arg[0][12];
  a106=(a106*a156);
  a002=arg[3][11];
  a106=(a106*a002);
  a079=(a079-a106);
  a106=PMPM_R(287.);
  a106=(a106*a036);
  a079=(a079*a106);
  a036=PMPM_R(4.9377420114420281e-03);
  a099=(a036*a142);
  a157=-PMPM_R(1.9600732691729883e-03);
  a099=(a099+a157);
  a099=(a136*a099);
  a099=(a099*a146);
  a146=arg[3][12];
  a099=(a099*a146);
  a079=(a079-a099);
  a099=PMPM_R(5.8802198075189646e-04);
  a112=(a099*a112);
  a128=-PMPM_R(8.3972065213075830e-01);
  a142=(a128*a142);
  a142=(a142+a141);
  a112=(a112*a142);
  a142=arg[3][13];
  a112=(a112+a142);
  a079=(a079/a112);
  res[0][6]=a079;
  a151=(a096+a151);
  a079=casadi_fmin(a151,a098);
  a112=casadi_fmax(a151,a098);
  a079=(a079/a112);
  a079=casadi_fmax(a097,a079);
  a079=casadi_fmin(a141,a079);
  a078=pmpm_pow(a079,a088);
  a079=(a079/a078);
  a079=(a141-a079);
  a079=pmpm_sqrt(a079);
  a078=(a015*a078);
  a079=(a079*a078);
  a079=(a079*a112);
  a112=(a151<=a098);
  a078=(a112?a141:0);
  a112=(!a112);
  a112=(a112?a093:0);
  a078=(a078+a112);
  a079=(a079*a078);
  a079=(a079*a004);
  a078=arg[0][10];
  a079=(a079*a078);
  a112=(a079*a074);
  a072=casadi_fmin(a096,a151);
  a108=casadi_fmax(a096,a151);
  a072=(a072/a108);
  a072=casadi_fmax(a097,a072);
  a072=casadi_fmin(a141,a072);
  a133=pmpm_pow(a072,a088);
  a072=(a072/a133);
  a072=(a141-a072);
  a072=pmpm_sqrt(a072);
  a133=(a015*a133);
  a072=(a072*a133);
  a072=(a072*a108);
  a108=(a096<=a151);
  a133=(a108?a141:0);
  a108=(!a108);
  a108=(a108?a093:0);
  a133=(a133+a108);
  a072=(a072*a133);
  a072=(a072*a004);
  a133=arg[0][13];
  a072=(a072*a133);
  a072=(a072*a002);
  a112=(a112-a072);
  a112=(a112*a106);
  a072=(a036*a149);
  a072=(a072+a157);
  a072=(a148*a072);
  a072=(a072*a151);
  a072=(a072*a146);
  a112=(a112-a072);
  a143=(a099*a143);
  a149=(a128*a149);
  a149=(a149+a141);
  a143=(a143*a149);
  a143=(a143+a142);
  a112=(a112/a143);
  res[0][7]=a112;
  a145=(a096+a145);
  a112=casadi_fmin(a145,a098);
  a143=casadi_fmax(a145,a098);
  a112=(a112/a143);
  a112=casadi_fmax(a097,a112);
  a112=casadi_fmin(a141,a112);
  a149=pmpm_pow(a112,a088);
  a112=(a112/a149);
  a112=(a141-a112);
  a112=pmpm_sqrt(a112);
  a149=(a015*a149);
  a112=(a112*a149);
  a112=(a112*a143);
  a098=(a145<=a098);
  a143=(a098?a141:0);
  a098=(!a098);
  a098=(a098?a093:0);
  a143=(a143+a098);
  a112=(a112*a143);
  a112=(a112*a004);
  a143=arg[0][11];
  a112=(a112*a143);
  a074=(a112*a074);
  a098=casadi_fmin(a096,a145);
  a149=casadi_fmax(a096,a145);
  a098=(a098/a149);
  a097=casadi_fmax(a097,a098);
  a097=casadi_fmin(a141,a097);
  a088=pmpm_pow(a097,a088);
  a097=(a097/a088);
  a097=(a141-a097);
  a097=pmpm_sqrt(a097);
  a015=(a015*a088);
  a097=(a097*a015);
  a097=(a097*a149);
  a096=(a096<=a145);
  a149=(a096?a141:0);
  a096=(!a096);
  a096=(a096?a093:0);
  a149=(a149+a096);
  a097=(a097*a149);
  a097=(a097*a004);
  a004=arg[0][14];
  a097=(a097*a004);
  a097=(a097*a002);
  a074=(a074-a097);
  a074=(a074*a106);
  a036=(a036*a138);
  a036=(a036+a157);
  a036=(a134*a036);
  a036=(a036*a145);
  a036=(a036*a146);
  a074=(a074-a036);
  a099=(a099*a115);
  a128=(a128*a138);
  a128=(a128+a141);
  a099=(a099*a128);
  a099=(a099+a142);
  a074=(a074/a099);
  res[0][8]=a074;
  a074=arg[1][0];
  a074=(a074-a081);
  a081=arg[3][15];
  a074=(a074/a081);
  res[0][9]=a074;
  a074=arg[1][1];
  a074=(a074-a078);
  a074=(a074/a081);
  res[0][10]=a074;
  a074=arg[1][2];
  a074=(a074-a143);
  a074=(a074/a081);
  res[0][11]=a074;
  a074=arg[1][3];
  a074=(a074-a156);
  a074=(a074/a081);
  res[0][12]=a074;
  a074=arg[1][4];
  a074=(a074-a133);
  a074=(a074/a081);
  res[0][13]=a074;
  a074=arg[1][5];
  a074=(a074-a004);
  a074=(a074/a081);
  res[0][14]=a074;
  a074=casadi_fabs(a136);
  a074=(a074*a135);
  a136=(a136-a074);
  a074=arg[3][20];
  a136=(a136/a074);
  res[0][15]=a136;
  a136=casadi_fabs(a148);
  a136=(a136*a086);
  a148=(a148-a136);
  a148=(a148/a074);
  res[0][16]=a148;
  a148=casadi_fabs(a134);
  a148=(a148*a118);
  a134=(a134-a148);
  a134=(a134/a074);
  res[0][17]=a134;
  a094=(a094+a079);
  a094=(a094+a112);
  a112=arg[3][21];
  a094=(a094*a112);
  a094=(a094-a095);
  a095=arg[3][22];
  a094=(a094/a095);
  res[0][18]=a094;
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


