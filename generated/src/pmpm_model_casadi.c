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
  casadi_real pmpm_sc0; PMPM_SINCOS(a02, pmpm_sc0, a03);
  a04=arg[0][0];
  casadi_real pmpm_sc1; PMPM_SINCOS(a04, a05, pmpm_sc1);
  a06=(a03*a05);
  a07=(a01*a06);
  a08=PMPM_R(6.1232339957367663e-18);
  a02=pmpm_sc0;
  a09=(a08*a02);
  a07=(a07-a09);
  a09=PMPM_R(3.3000000000000002e-01);
  a10=(a07+a09);
  a10=casadi_sq(a10);
  a11=arg[0][2];
  casadi_real pmpm_sc2; PMPM_SINCOS(a11, pmpm_sc2, a12);
  a04=pmpm_sc1;
  a13=(a12*a04);
  a05=(a05*a02);
  a11=pmpm_sc2;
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
  casadi_real pmpm_sc3; PMPM_SINCOS(a02, pmpm_sc3, a03);
  a04=arg[0][0];
  casadi_real pmpm_sc4; PMPM_SINCOS(a04, a05, pmpm_sc4);
  a06=(a03*a05);
  a07=(a00*a06);
  a08=PMPM_R(6.1232339957367663e-18);
  a02=pmpm_sc3;
  a09=(a08*a02);
  a07=(a07-a09);
  a09=(a01*a07);
  a10=-PMPM_R(3.3000000000000002e-01);
  a11=arg[0][2];
  casadi_real pmpm_sc5; PMPM_SINCOS(a11, pmpm_sc5, a12);
  a04=pmpm_sc4;
  a13=(a12*a04);
  a14=(a05*a02);
  a11=pmpm_sc5;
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
  casadi_real pmpm_sc6; PMPM_SINCOS(a04, pmpm_sc6, a05);
  a06=arg[0][0];
  casadi_real pmpm_sc7; PMPM_SINCOS(a06, a07, pmpm_sc7);
  a08=(a05*a07);
  a09=(a03*a08);
  a10=PMPM_R(6.1232339957367663e-18);
  a04=pmpm_sc6;
  a11=(a10*a04);
  a09=(a09-a11);
  a11=(a02*a09);
  a12=-PMPM_R(3.3000000000000002e-01);
  a13=arg[0][2];
  casadi_real pmpm_sc8; PMPM_SINCOS(a13, pmpm_sc8, a14);
  a06=pmpm_sc7;
  a15=(a14*a06);
  a07=(a07*a04);
  a13=pmpm_sc8;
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
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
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
  a16=PMPM_R(3.3000000000000002e-01);
  a17=(a07+a16);
  a18=casadi_sq(a17);
  a19=(a14+a00);
  a20=casadi_sq(a19);
  a18=(a18+a20);
  a05=(a05*a12);
  a04=(a04*a11);
  a05=(a05-a04);
  a04=(a01*a05);
  a20=(a03*a12);
  a21=(a08*a20);
  a04=(a04+a21);
  a21=-PMPM_R(6.1232339957367663e-18);
  a22=(a04+a21);
  a23=casadi_sq(a22);
  a18=(a18+a23);
  a23=pmpm_sqrt(a18);
  a24=(a09/a23);
  a25=(a24*a20);
  a26=(a08*a07);
  a27=(a16*a04);
  a26=(a26+a27);
  a27=(a26/a23);
  a28=(a27*a15);
  a25=(a25+a28);
  a28=(a01*a04);
  a29=(a21*a14);
  a28=(a28+a29);
  a29=(a28/a23);
  a30=(a29*a02);
  a25=(a25-a30);
  a30=PMPM_R(8473.);
  a31=PMPM_R(3.3333333333333335e+00);
  a32=PMPM_R(3.5999999999999999e-01);
  a33=(a32-a23);
  a34=(a31*a33);
  a35=casadi_sq(a34);
  a35=(a30*a35);
  a36=-PMPM_R(2.9500000000000000e+01);
  a35=(a35+a36);
  a37=-PMPM_R(10440.);
  a38=(a37*a33);
  a35=(a35+a38);
  a38=PMPM_R(4.2700000000000004e-03);
  a39=PMPM_R(1.);
  a34=(a39-a34);
  a40=casadi_sq(a34);
  a41=(a38*a40);
  a42=-PMPM_R(1.6999999999999999e-03);
  a41=(a41+a42);
  a43=arg[2][0];
  a44=(a41*a43);
  a35=(a35+a44);
  a44=(a25*a35);
  a45=PMPM_R(5.0000000000000017e-02);
  a46=-PMPM_R(5.0000000000000017e-02);
  a47=(a46*a06);
  a48=-PMPM_R(8.6602540378443865e-02);
  a49=(a48*a02);
  a47=(a47-a49);
  a49=(a45*a47);
  a50=(a46*a13);
  a51=(a48*a15);
  a50=(a50+a51);
  a51=(a10*a50);
  a49=(a49+a51);
  a51=(a50+a45);
  a52=casadi_sq(a51);
  a53=(a46*a05);
  a54=(a48*a20);
  a53=(a53+a54);
  a54=PMPM_R(8.6602540378443865e-02);
  a55=(a53+a54);
  a56=casadi_sq(a55);
  a52=(a52+a56);
  a56=(a47+a16);
  a57=casadi_sq(a56);
  a52=(a52+a57);
  a57=pmpm_sqrt(a52);
  a58=(a49/a57);
  a59=(a58*a20);
  a60=(a16*a53);
  a61=(a48*a47);
  a60=(a60+a61);
  a61=(a60/a57);
  a62=(a61*a15);
  a59=(a59+a62);
  a62=(a54*a50);
  a63=(a46*a53);
  a62=(a62+a63);
  a63=(a62/a57);
  a64=(a63*a02);
  a59=(a59-a64);
  a64=(a32-a57);
  a65=(a31*a64);
  a66=casadi_sq(a65);
  a66=(a30*a66);
  a66=(a66+a36);
  a67=(a37*a64);
  a66=(a66+a67);
  a65=(a39-a65);
  a67=casadi_sq(a65);
  a68=(a38*a67);
  a68=(a68+a42);
  a69=arg[2][1];
  a70=(a68*a69);
  a66=(a66+a70);
  a70=(a59*a66);
  a44=(a44+a70);
  a70=PMPM_R(5.0000000000000044e-02);
  a71=-PMPM_R(5.0000000000000044e-02);
  a06=(a71*a06);
  a72=PMPM_R(8.6602540378443837e-02);
  a73=(a72*a02);
  a06=(a06-a73);
  a73=(a70*a06);
  a13=(a71*a13);
  a74=(a72*a15);
  a13=(a13+a74);
  a10=(a10*a13);
  a73=(a73+a10);
  a10=(a13+a70);
  a74=casadi_sq(a10);
  a75=(a06+a16);
  a76=casadi_sq(a75);
  a74=(a74+a76);
  a05=(a71*a05);
  a76=(a72*a20);
  a05=(a05+a76);
  a76=-PMPM_R(8.6602540378443837e-02);
  a77=(a05+a76);
  a78=casadi_sq(a77);
  a74=(a74+a78);
  a78=pmpm_sqrt(a74);
  a79=(a73/a78);
  a80=(a79*a20);
  a81=(a72*a06);
  a82=(a16*a05);
  a81=(a81+a82);
  a82=(a81/a78);
  a83=(a82*a15);
  a80=(a80+a83);
  a83=(a76*a13);
  a84=(a71*a05);
  a83=(a83+a84);
  a84=(a83/a78);
  a85=(a84*a02);
  a80=(a80-a85);
  a32=(a32-a78);
  a31=(a31*a32);
  a85=casadi_sq(a31);
  a30=(a30*a85);
  a30=(a30+a36);
  a36=(a37*a32);
  a30=(a30+a36);
  a31=(a39-a31);
  a36=casadi_sq(a31);
  a38=(a38*a36);
  a38=(a38+a42);
  a42=arg[2][2];
  a85=(a38*a42);
  a30=(a30+a85);
  a85=(a80*a30);
  a44=(a44+a85);
  res[0][0]=a44;
  a44=(a27*a12);
  a85=(a24*a11);
  a44=(a44-a85);
  a85=(a44*a35);
  a86=(a61*a12);
  a87=(a58*a11);
  a86=(a86-a87);
  a87=(a86*a66);
  a85=(a85+a87);
  a87=(a82*a12);
  a88=(a79*a11);
  a87=(a87-a88);
  a88=(a87*a30);
  a85=(a85+a88);
  res[0][1]=a85;
  a85=PMPM_R(3.3333333333333331e-01);
  a88=(a85*a35);
  a89=(a85*a66);
  a88=(a88+a89);
  a89=(a85*a30);
  a88=(a88+a89);
  res[0][2]=a88;
  a88=arg[1][0];
  a89=(a20*a88);
  a90=arg[1][1];
  a91=(a11*a90);
  a89=(a89-a91);
  a91=(a14*a89);
  a92=(a15*a88);
  a93=(a12*a90);
  a92=(a92+a93);
  a93=(a04*a92);
  a91=(a91-a93);
  a93=(a91/a23);
  a00=(a00*a93);
  a17=(a17/a23);
  a91=(a91*a17);
  a19=(a19/a23);
  a17=arg[1][2];
  a94=(a02*a88);
  a94=(a17-a94);
  a04=(a04*a94);
  a95=(a07*a89);
  a04=(a04-a95);
  a19=(a19*a04);
  a91=(a91+a19);
  a22=(a22/a23);
  a07=(a07*a92);
  a14=(a14*a94);
  a07=(a07-a14);
  a22=(a22*a07);
  a91=(a91+a22);
  a91=(a91/a18);
  a09=(a91*a09);
  a00=(a00-a09);
  a09=(a16/a23);
  a18=(a09*a04);
  a00=(a00-a18);
  a18=(a00*a20);
  a08=(a08*a93);
  a26=(a91*a26);
  a08=(a08-a26);
  a09=(a09*a07);
  a08=(a08+a09);
  a09=(a08*a15);
  a18=(a18+a09);
  a01=(a01*a07);
  a01=(a01/a23);
  a91=(a91*a28);
  a01=(a01-a91);
  a21=(a21*a04);
  a21=(a21/a23);
  a01=(a01+a21);
  a21=(a01*a02);
  a18=(a18-a21);
  a21=(a02*a90);
  a23=(a21*a12);
  a04=(a15*a17);
  a23=(a23+a04);
  a04=(a24*a23);
  a18=(a18-a04);
  a04=(a20*a17);
  a21=(a21*a11);
  a04=(a04-a21);
  a21=(a27*a04);
  a18=(a18+a21);
  a03=(a03*a90);
  a21=(a29*a03);
  a18=(a18-a21);
  a21=(a18*a35);
  a91=(a50*a89);
  a28=(a53*a92);
  a91=(a91-a28);
  a28=(a91/a57);
  a45=(a45*a28);
  a51=(a51/a57);
  a53=(a53*a94);
  a07=(a47*a89);
  a53=(a53-a07);
  a51=(a51*a53);
  a55=(a55/a57);
  a47=(a47*a92);
  a50=(a50*a94);
  a47=(a47-a50);
  a55=(a55*a47);
  a51=(a51+a55);
  a56=(a56/a57);
  a91=(a91*a56);
  a51=(a51+a91);
  a51=(a51/a52);
  a49=(a51*a49);
  a45=(a45-a49);
  a49=(a16/a57);
  a52=(a49*a53);
  a45=(a45-a52);
  a52=(a45*a20);
  a48=(a48*a28);
  a60=(a51*a60);
  a48=(a48-a60);
  a49=(a49*a47);
  a48=(a48+a49);
  a49=(a48*a15);
  a52=(a52+a49);
  a54=(a54*a53);
  a54=(a54/a57);
  a51=(a51*a62);
  a54=(a54-a51);
  a46=(a46*a47);
  a46=(a46/a57);
  a54=(a54+a46);
  a46=(a54*a02);
  a52=(a52-a46);
  a46=(a58*a23);
  a52=(a52-a46);
  a46=(a61*a04);
  a52=(a52+a46);
  a46=(a63*a03);
  a52=(a52-a46);
  a46=(a52*a66);
  a21=(a21+a46);
  a46=(a13*a89);
  a57=(a05*a92);
  a46=(a46-a57);
  a57=(a46/a78);
  a70=(a70*a57);
  a10=(a10/a78);
  a05=(a05*a94);
  a89=(a06*a89);
  a05=(a05-a89);
  a10=(a10*a05);
  a75=(a75/a78);
  a46=(a46*a75);
  a10=(a10+a46);
  a77=(a77/a78);
  a06=(a06*a92);
  a13=(a13*a94);
  a06=(a06-a13);
  a77=(a77*a06);
  a10=(a10+a77);
  a10=(a10/a74);
  a73=(a10*a73);
  a70=(a70-a73);
  a16=(a16/a78);
  a73=(a16*a05);
  a70=(a70-a73);
  a20=(a70*a20);
  a72=(a72*a57);
  a81=(a10*a81);
  a72=(a72-a81);
  a16=(a16*a06);
  a72=(a72+a16);
  a15=(a72*a15);
  a20=(a20+a15);
  a76=(a76*a05);
  a76=(a76/a78);
  a10=(a10*a83);
  a76=(a76-a10);
  a71=(a71*a06);
  a71=(a71/a78);
  a76=(a76+a71);
  a02=(a76*a02);
  a20=(a20-a02);
  a23=(a79*a23);
  a20=(a20-a23);
  a04=(a82*a04);
  a20=(a20+a04);
  a03=(a84*a03);
  a20=(a20-a03);
  a03=(a20*a30);
  a21=(a21+a03);
  a03=(a25*a88);
  a29=(a29*a17);
  a03=(a03+a29);
  a29=(a44*a90);
  a03=(a03+a29);
  a29=PMPM_R(1.8828888888888891e+05);
  a33=(a29*a33);
  a33=(a33+a37);
  a04=-PMPM_R(2.8466666666666671e-02);
  a23=(a04*a34);
  a23=(a23*a43);
  a33=(a33+a23);
  a33=(a03*a33);
  a23=(a33*a25);
  a21=(a21+a23);
  a23=(a59*a88);
  a63=(a63*a17);
  a23=(a23+a63);
  a63=(a86*a90);
  a23=(a23+a63);
  a64=(a29*a64);
  a64=(a64+a37);
  a63=(a04*a65);
  a63=(a63*a69);
  a64=(a64+a63);
  a64=(a23*a64);
  a63=(a64*a59);
  a21=(a21+a63);
  a88=(a80*a88);
  a84=(a84*a17);
  a88=(a88+a84);
  a90=(a87*a90);
  a88=(a88+a90);
  a29=(a29*a32);
  a29=(a29+a37);
  a04=(a04*a31);
  a04=(a04*a42);
  a29=(a29+a04);
  a29=(a88*a29);
  a04=(a29*a80);
  a21=(a21+a04);
  a04=PMPM_R(4.9377420114420281e-03);
  a37=(a04*a40);
  a32=-PMPM_R(1.9600732691729883e-03);
  a37=(a37+a32);
  a03=(a03*a37);
  a37=PMPM_R(5.8802198075189646e-04);
  a34=(a37*a34);
  a90=-PMPM_R(8.3972065213075830e-01);
  a40=(a90*a40);
  a40=(a40+a39);
  a34=(a34*a40);
  a40=PMPM_R(1.0000000000000001e-05);
  a34=(a34+a40);
  a03=(a03/a34);
  a84=PMPM_R(101325.);
  a43=(a84+a43);
  a03=(a03*a43);
  a03=(a03*a41);
  a43=(a03*a25);
  a63=arg[4][0];
  a02=(a43*a63);
  a02=(a21-a02);
  a71=(a04*a67);
  a71=(a71+a32);
  a23=(a23*a71);
  a65=(a37*a65);
  a67=(a90*a67);
  a67=(a67+a39);
  a65=(a65*a67);
  a65=(a65+a40);
  a23=(a23/a65);
  a69=(a84+a69);
  a23=(a23*a69);
  a23=(a23*a68);
  a69=(a23*a59);
  a67=arg[4][1];
  a71=(a69*a67);
  a02=(a02-a71);
  a04=(a04*a36);
  a04=(a04+a32);
  a88=(a88*a04);
  a37=(a37*a31);
  a90=(a90*a36);
  a90=(a90+a39);
  a37=(a37*a90);
  a37=(a37+a40);
  a88=(a88/a37);
  a84=(a84+a42);
  a88=(a88*a84);
  a88=(a88*a38);
  a84=(a88*a80);
  a42=arg[4][2];
  a40=(a84*a42);
  a02=(a02-a40);
  res[1][0]=a02;
  a08=(a08*a12);
  a00=(a00*a11);
  a08=(a08-a00);
  a00=(a12*a17);
  a24=(a24*a00);
  a08=(a08-a24);
  a17=(a11*a17);
  a27=(a27*a17);
  a08=(a08-a27);
  a35=(a08*a35);
  a48=(a48*a12);
  a45=(a45*a11);
  a48=(a48-a45);
  a58=(a58*a00);
  a48=(a48-a58);
  a61=(a61*a17);
  a48=(a48-a61);
  a66=(a48*a66);
  a35=(a35+a66);
  a72=(a72*a12);
  a70=(a70*a11);
  a72=(a72-a70);
  a79=(a79*a00);
  a72=(a72-a79);
  a82=(a82*a17);
  a72=(a72-a82);
  a30=(a72*a30);
  a35=(a35+a30);
  a30=(a33*a44);
  a35=(a35+a30);
  a30=(a64*a86);
  a35=(a35+a30);
  a30=(a29*a87);
  a35=(a35+a30);
  a30=(a03*a44);
  a82=(a30*a63);
  a82=(a35-a82);
  a17=(a23*a86);
  a79=(a17*a67);
  a82=(a82-a79);
  a79=(a88*a87);
  a00=(a79*a42);
  a82=(a82-a00);
  res[1][1]=a82;
  a33=(a85*a33);
  a64=(a85*a64);
  a33=(a33+a64);
  a29=(a85*a29);
  a33=(a33+a29);
  a29=-PMPM_R(3.3333333333333331e-01);
  a03=(a29*a03);
  a63=(a03*a63);
  a63=(a33+a63);
  a23=(a29*a23);
  a67=(a23*a67);
  a63=(a63+a67);
  a29=(a29*a88);
  a42=(a29*a42);
  a63=(a63+a42);
  res[1][2]=a63;
  a63=PMPM_R(8.4134049999999988e+04);
  a34=(a63/a34);
  a34=(a34*a41);
  a41=arg[4][3];
  a41=(a34*a41);
  a42=(a25*a41);
  res[2][0]=a42;
  a42=(a44*a41);
  res[2][1]=a42;
  a41=(a85*a41);
  res[2][2]=a41;
  a65=(a63/a65);
  a65=(a65*a68);
  a68=arg[4][4];
  a68=(a65*a68);
  a41=(a59*a68);
  res[2][3]=a41;
  a41=(a86*a68);
  res[2][4]=a41;
  a68=(a85*a68);
  res[2][5]=a68;
  a63=(a63/a37);
  a63=(a63*a38);
  a38=arg[4][5];
  a38=(a63*a38);
  a37=(a80*a38);
  res[2][6]=a37;
  a37=(a87*a38);
  res[2][7]=a37;
  a38=(a85*a38);
  res[2][8]=a38;
  res[3][0]=a21;
  res[3][1]=a35;
  res[3][2]=a33;
  a43=(-a43);
  res[4][0]=a43;
  a30=(-a30);
  res[4][1]=a30;
  res[4][2]=a03;
  a69=(-a69);
  res[4][3]=a69;
  a17=(-a17);
  res[4][4]=a17;
  res[4][5]=a23;
  a84=(-a84);
  res[4][6]=a84;
  a79=(-a79);
  res[4][7]=a79;
  res[4][8]=a29;
  a29=arg[3][0];
  a34=(a34*a29);
  a29=(a25*a34);
  res[4][9]=a29;
  a29=(a44*a34);
  res[4][10]=a29;
  a34=(a85*a34);
  res[4][11]=a34;
  a34=arg[3][1];
  a65=(a65*a34);
  a34=(a59*a65);
  res[4][12]=a34;
  a34=(a86*a65);
  res[4][13]=a34;
  a65=(a85*a65);
  res[4][14]=a65;
  a65=arg[3][2];
  a63=(a63*a65);
  a65=(a80*a63);
  res[4][15]=a65;
  a65=(a87*a63);
  res[4][16]=a65;
  a63=(a85*a63);
  res[4][17]=a63;
  res[4][18]=a39;
  a63=PMPM_R(0.);
  res[4][19]=a63;
  res[4][20]=a63;
  res[4][21]=a63;
  res[4][22]=a39;
  res[4][23]=a63;
  res[4][24]=a63;
  res[4][25]=a63;
  res[4][26]=a39;
  res[5][0]=a25;
  res[5][1]=a44;
  res[5][2]=a85;
  res[5][3]=a59;
  res[5][4]=a86;
  res[5][5]=a85;
  res[5][6]=a80;
  res[5][7]=a87;
  res[5][8]=a85;
  res[6][0]=a18;
  res[6][1]=a52;
  res[6][2]=a20;
  res[6][3]=a08;
  res[6][4]=a48;
  res[6][5]=a72;
  res[6][6]=a01;
  res[6][7]=a54;
  res[6][8]=a76;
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
  casadi_real a144, a145, a146, a147, a148, a149;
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
  a020=(a018+a002);
  a021=casadi_sq(a020);
  a022=(a004*a011);
  a023=(a003*a006);
  a024=(a023*a009);
  a022=(a022+a024);
  a024=(a001*a022);
  a025=(a014*a003);
  a026=(a013*a025);
  a024=(a024+a026);
  a026=-PMPM_R(1.0000000000000001e-01);
  a027=(a024+a026);
  a028=casadi_sq(a027);
  a021=(a021+a028);
  a028=-PMPM_R(6.1232339957367663e-18);
  a029=(a012+a028);
  a030=casadi_sq(a029);
  a021=(a021+a030);
  a030=pmpm_sqrt(a021);
  a031=(a019/a030);
  a032=(a031*a004);
  a033=(a026*a018);
  a034=-PMPM_R(3.3000000000000002e-01);
  a035=(a034*a024);
  a033=(a033+a035);
  a035=(a033/a030);
  a036=(a035*a003);
  a032=(a032-a036);
  a036=casadi_sq(a032);
  a036=(a001*a036);
  a037=PMPM_R(2.9999999999999999e-02);
  a038=casadi_sq(a011);
  a038=(a037*a038);
  a036=(a036+a038);
  a038=-PMPM_R(5.0000000000000017e-02);
  a039=(a038*a010);
  a040=-PMPM_R(8.6602540378443865e-02);
  a041=(a040*a015);
  a039=(a039+a041);
  a041=(a002*a039);
  a042=(a038*a017);
  a043=(a040*a006);
  a042=(a042-a043);
  a043=(a040*a042);
  a043=(a041+a043);
  a044=(a038*a022);
  a045=(a040*a025);
  a044=(a044+a045);
  a045=PMPM_R(5.0000000000000017e-02);
  a046=(a044+a045);
  a047=casadi_sq(a046);
  a048=PMPM_R(8.6602540378443865e-02);
  a049=(a039+a048);
  a050=casadi_sq(a049);
  a047=(a047+a050);
  a050=(a042+a002);
  a051=casadi_sq(a050);
  a047=(a047+a051);
  a051=pmpm_sqrt(a047);
  a052=(a043/a051);
  a053=(a052*a004);
  a054=(a045*a042);
  a055=(a034*a044);
  a054=(a054+a055);
  a055=(a054/a051);
  a056=(a055*a003);
  a053=(a053-a056);
  a056=casadi_sq(a053);
  a056=(a001*a056);
  a036=(a036+a056);
  a056=-PMPM_R(5.0000000000000044e-02);
  a010=(a056*a010);
  a057=PMPM_R(8.6602540378443837e-02);
  a058=(a057*a015);
  a010=(a010+a058);
  a058=(a002*a010);
  a017=(a056*a017);
  a059=(a057*a006);
  a017=(a017-a059);
  a059=(a057*a017);
  a059=(a058+a059);
  a022=(a056*a022);
  a060=(a057*a025);
  a022=(a022+a060);
  a060=PMPM_R(5.0000000000000044e-02);
  a061=(a022+a060);
  a062=casadi_sq(a061);
  a063=(a017+a002);
  a064=casadi_sq(a063);
  a062=(a062+a064);
  a064=-PMPM_R(8.6602540378443837e-02);
  a065=(a010+a064);
  a066=casadi_sq(a065);
  a062=(a062+a066);
  a066=pmpm_sqrt(a062);
  a067=(a059/a066);
  a068=(a067*a004);
  a069=(a060*a017);
  a034=(a034*a022);
  a069=(a069+a034);
  a034=(a069/a066);
  a070=(a034*a003);
  a068=(a068-a070);
  a070=casadi_sq(a068);
  a070=(a001*a070);
  a036=(a036+a070);
  a070=PMPM_R(2.0000000000000000e-02);
  a071=casadi_sq(a009);
  a070=(a070*a071);
  a036=(a036+a070);
  a070=(a035*a015);
  a071=(a031*a025);
  a070=(a070+a071);
  a071=(a001*a012);
  a028=(a028*a024);
  a071=(a071+a028);
  a028=(a071/a030);
  a072=(a028*a006);
  a070=(a070-a072);
  a072=casadi_sq(a070);
  a072=(a001*a072);
  a072=(a072+a037);
  a037=(a055*a015);
  a073=(a052*a025);
  a037=(a037+a073);
  a073=(a048*a044);
  a038=(a038*a039);
  a073=(a073+a038);
  a038=(a073/a051);
  a074=(a038*a006);
  a037=(a037-a074);
  a074=casadi_sq(a037);
  a074=(a001*a074);
  a072=(a072+a074);
  a074=(a034*a015);
  a075=(a067*a025);
  a074=(a074+a075);
  a064=(a064*a022);
  a056=(a056*a010);
  a064=(a064+a056);
  a056=(a064/a066);
  a075=(a056*a006);
  a074=(a074-a075);
  a075=casadi_sq(a074);
  a075=(a001*a075);
  a072=(a072+a075);
  a075=(a072*a036);
  a076=(a001*a070);
  a077=(a032*a076);
  a078=(a001*a037);
  a079=(a053*a078);
  a077=(a077+a079);
  a079=(a001*a074);
  a080=(a068*a079);
  a077=(a077+a080);
  a080=casadi_sq(a077);
  a075=(a075-a080);
  a080=(a036/a075);
  a081=arg[1][0];
  a082=arg[4][0];
  a083=(a081-a082);
  a084=arg[3][0];
  a008=(a008-a084);
  a084=arg[7][0];
  a008=(a008*a084);
  a008=(a083+a008);
  a085=(a080*a008);
  a086=(a077/a075);
  a087=arg[1][1];
  a088=arg[4][1];
  a089=(a087-a088);
  a090=arg[3][1];
  a005=(a005-a090);
  a090=arg[7][1];
  a005=(a005*a090);
  a005=(a089+a005);
  a091=(a086*a005);
  a085=(a085-a091);
  a091=arg[7][21];
  a092=(a085/a091);
  a093=PMPM_R(2.5000000000000000e-01);
  a094=PMPM_R(9.4999999999999996e-01);
  a095=(a015*a081);
  a096=(a003*a087);
  a097=(a095-a096);
  a098=(a097*a015);
  a099=casadi_sq(a098);
  a100=PMPM_R(9.9999999999999995e-07);
  a099=(a099+a100);
  a099=pmpm_sqrt(a099);
  a101=(a094*a099);
  a102=PMPM_R(1.2012005999998500e+01);
  a103=arg[7][26];
  a102=(a102+a103);
  a101=(a101+a102);
  a102=(a025*a081);
  a103=(a004*a087);
  a104=(a102+a103);
  a105=(a104*a025);
  a106=casadi_sq(a105);
  a106=(a106+a100);
  a106=pmpm_sqrt(a106);
  a107=(a094*a106);
  a101=(a101+a107);
  a107=arg[1][2];
  a108=(a006*a081);
  a109=(a107-a108);
  a109=(a109*a006);
  a110=casadi_sq(a109);
  a110=(a110+a100);
  a110=pmpm_sqrt(a110);
  a111=(a094*a110);
  a101=(a101+a111);
  a111=casadi_sq(a101);
  a111=(a093*a111);
  a112=(a092*a111);
  a000=(a000-a112);
  a083=(a083*a084);
  a112=arg[5][0];
  a083=(a083-a112);
  a113=(a072*a083);
  a000=(a000-a113);
  a089=(a089*a090);
  a113=arg[5][1];
  a089=(a089-a113);
  a114=(a077*a089);
  a000=(a000-a114);
  a114=arg[7][2];
  a115=(a008*a114);
  a116=(a072*a115);
  a000=(a000-a116);
  a116=arg[7][3];
  a117=(a005*a116);
  a118=(a077*a117);
  a000=(a000-a118);
  a118=arg[2][0];
  a119=(a098*a118);
  a000=(a000+a119);
  a119=arg[2][1];
  a120=(a105*a119);
  a000=(a000+a120);
  a120=arg[2][2];
  a121=(a109*a120);
  a000=(a000-a121);
  res[0][0]=a000;
  a000=arg[2][4];
  a121=(a072/a075);
  a122=(a121*a005);
  a123=(a086*a008);
  a122=(a122-a123);
  a123=arg[7][22];
  a124=(a122/a123);
  a097=(a097*a003);
  a125=casadi_sq(a097);
  a125=(a125+a100);
  a125=pmpm_sqrt(a125);
  a126=(a094*a125);
  a127=PMPM_R(1.2012955999998500e+01);
  a128=arg[7][27];
  a127=(a127+a128);
  a126=(a126+a127);
  a104=(a104*a004);
  a127=casadi_sq(a104);
  a127=(a127+a100);
  a127=pmpm_sqrt(a127);
  a100=(a094*a127);
  a126=(a126+a100);
  a100=casadi_sq(a126);
  a093=(a093*a100);
  a100=(a124*a093);
  a000=(a000-a100);
  a100=(a077*a083);
  a000=(a000-a100);
  a100=(a036*a089);
  a000=(a000-a100);
  a100=(a077*a115);
  a000=(a000-a100);
  a100=(a036*a117);
  a000=(a000-a100);
  a100=(a097*a118);
  a000=(a000-a100);
  a100=(a104*a119);
  a000=(a000+a100);
  res[0][1]=a000;
  a000=PMPM_R(150.);
  res[0][2]=a000;
  a000=(a024*a015);
  a100=(a012*a025);
  a000=(a000-a100);
  a100=(a000/a030);
  a128=(a013*a100);
  a029=(a029/a030);
  a129=(a018*a025);
  a130=(a024*a006);
  a129=(a129+a130);
  a130=(a029*a129);
  a027=(a027/a030);
  a131=(a012*a006);
  a132=(a018*a015);
  a131=(a131+a132);
  a132=(a027*a131);
  a130=(a130-a132);
  a020=(a020/a030);
  a000=(a020*a000);
  a130=(a130+a000);
  a130=(a130/a021);
  a000=(a130*a019);
  a128=(a128-a000);
  a000=(a002/a030);
  a132=(a000*a129);
  a128=(a128+a132);
  a132=(a128*a004);
  a026=(a026*a100);
  a100=(a130*a033);
  a026=(a026-a100);
  a100=(a000*a131);
  a026=(a026+a100);
  a100=(a026*a003);
  a132=(a132-a100);
  a100=PMPM_R(2.0000000000000001e-01);
  a133=(a100*a032);
  a134=(a132*a133);
  a135=(a044*a015);
  a136=(a039*a025);
  a135=(a135-a136);
  a136=(a135/a051);
  a040=(a040*a136);
  a049=(a049/a051);
  a137=(a042*a025);
  a138=(a044*a006);
  a137=(a137+a138);
  a138=(a049*a137);
  a046=(a046/a051);
  a139=(a039*a006);
  a140=(a042*a015);
  a139=(a139+a140);
  a140=(a046*a139);
  a138=(a138-a140);
  a050=(a050/a051);
  a135=(a050*a135);
  a138=(a138+a135);
  a138=(a138/a047);
  a135=(a138*a043);
  a040=(a040-a135);
  a135=(a002/a051);
  a140=(a135*a137);
  a040=(a040+a140);
  a140=(a040*a004);
  a136=(a045*a136);
  a141=(a138*a054);
  a136=(a136-a141);
  a141=(a135*a139);
  a136=(a136+a141);
  a141=(a136*a003);
  a140=(a140-a141);
  a141=(a100*a053);
  a142=(a140*a141);
  a134=(a134+a142);
  a142=(a022*a015);
  a143=(a010*a025);
  a142=(a142-a143);
  a143=(a142/a066);
  a144=(a057*a143);
  a065=(a065/a066);
  a145=(a017*a025);
  a146=(a022*a006);
  a145=(a145+a146);
  a146=(a065*a145);
  a061=(a061/a066);
  a147=(a010*a006);
  a148=(a017*a015);
  a147=(a147+a148);
  a148=(a061*a147);
  a146=(a146-a148);
  a063=(a063/a066);
  a142=(a063*a142);
  a146=(a146+a142);
  a146=(a146/a062);
  a142=(a146*a059);
  a144=(a144-a142);
  a002=(a002/a066);
  a142=(a002*a145);
  a144=(a144+a142);
  a142=(a144*a004);
  a143=(a060*a143);
  a148=(a146*a069);
  a143=(a143-a148);
  a148=(a002*a147);
  a143=(a143+a148);
  a148=(a143*a003);
  a142=(a142-a148);
  a148=(a100*a068);
  a149=(a142*a148);
  a134=(a134+a149);
  a149=PMPM_R(5.9999999999999998e-02);
  a149=(a149*a011);
  a149=(a149*a009);
  a134=(a134-a149);
  a149=PMPM_R(4.0000000000000001e-02);
  a149=(a149*a009);
  a149=(a149*a011);
  a134=(a134+a149);
  a149=(a134/a075);
  a011=(a134*a072);
  a026=(a026*a015);
  a128=(a128*a025);
  a026=(a026+a128);
  a128=(a001/a030);
  a129=(a128*a129);
  a130=(a130*a071);
  a129=(a129-a130);
  a013=(a013/a030);
  a131=(a013*a131);
  a129=(a129+a131);
  a129=(a129*a006);
  a026=(a026-a129);
  a070=(a100*a070);
  a129=(a026*a070);
  a136=(a136*a015);
  a040=(a040*a025);
  a136=(a136+a040);
  a138=(a138*a073);
  a048=(a048/a051);
  a139=(a048*a139);
  a138=(a138+a139);
  a045=(a045/a051);
  a137=(a045*a137);
  a138=(a138+a137);
  a138=(a138*a006);
  a136=(a136+a138);
  a037=(a100*a037);
  a138=(a136*a037);
  a129=(a129+a138);
  a143=(a143*a015);
  a144=(a144*a025);
  a143=(a143+a144);
  a057=(a057/a066);
  a147=(a057*a147);
  a146=(a146*a064);
  a147=(a147-a146);
  a060=(a060/a066);
  a145=(a060*a145);
  a147=(a147-a145);
  a147=(a147*a006);
  a143=(a143-a147);
  a100=(a100*a074);
  a074=(a143*a100);
  a129=(a129+a074);
  a074=(a129*a036);
  a011=(a011+a074);
  a074=(PMPM_R(2.)*a077);
  a053=(a001*a053);
  a136=(a136*a053);
  a068=(a001*a068);
  a143=(a143*a068);
  a136=(a136+a143);
  a132=(a132*a076);
  a136=(a136+a132);
  a140=(a140*a078);
  a136=(a136+a140);
  a142=(a142*a079);
  a136=(a136+a142);
  a001=(a001*a032);
  a026=(a026*a001);
  a136=(a136+a026);
  a026=(a074*a136);
  a011=(a011-a026);
  a026=casadi_sq(a075);
  a011=(a011/a026);
  a032=(a011*a036);
  a149=(a149-a032);
  a149=(a149*a008);
  a032=(a080*a084);
  a149=(a149+a032);
  a032=(a011*a077);
  a142=(a136/a075);
  a032=(a032-a142);
  a142=(a032*a005);
  a149=(a149+a142);
  a111=(a111/a091);
  a149=(a149*a111);
  a115=(a115+a083);
  a083=(a129*a115);
  a149=(a149+a083);
  a117=(a117+a089);
  a089=(a136*a117);
  a149=(a149+a089);
  a089=(a072*a084);
  a083=(a089*a114);
  a149=(a149+a083);
  a149=(-a149);
  res[1][0]=a149;
  a032=(a032*a008);
  a149=(a086*a084);
  a032=(a032-a149);
  a129=(a129/a075);
  a011=(a011*a072);
  a129=(a129-a011);
  a129=(a129*a005);
  a032=(a032+a129);
  a093=(a093/a123);
  a032=(a032*a093);
  a136=(a136*a115);
  a032=(a032+a136);
  a134=(a134*a117);
  a032=(a032+a134);
  a134=(a077*a084);
  a136=(a134*a114);
  a032=(a032+a136);
  a032=(-a032);
  res[1][1]=a032;
  a032=PMPM_R(0.);
  res[1][2]=a032;
  a136=-PMPM_R(2.);
  a123=(a136*a095);
  a123=(a096+a123);
  a129=(a123*a007);
  a011=(a129*a118);
  a149=(a018*a004);
  a083=(a000*a149);
  a091=(a029*a149);
  a018=(a018*a003);
  a142=(a027*a018);
  a091=(a091+a142);
  a142=(a024*a003);
  a140=(a012*a004);
  a142=(a142+a140);
  a020=(a020*a142);
  a091=(a091-a020);
  a091=(a091/a021);
  a020=(a091*a019);
  a083=(a083-a020);
  a020=(a013*a142);
  a083=(a083-a020);
  a020=(a083*a004);
  a142=(a128*a142);
  a140=(a091*a033);
  a132=(a000*a018);
  a140=(a140+a132);
  a142=(a142-a140);
  a140=(a142*a003);
  a020=(a020-a140);
  a140=(a020*a133);
  a132=(a042*a004);
  a143=(a049*a132);
  a042=(a042*a003);
  a147=(a046*a042);
  a143=(a143+a147);
  a147=(a044*a003);
  a145=(a039*a004);
  a147=(a147+a145);
  a050=(a050*a147);
  a143=(a143-a050);
  a143=(a143/a047);
  a050=(a143*a054);
  a145=(a045*a147);
  a050=(a050+a145);
  a145=(a135*a042);
  a050=(a050+a145);
  a145=(a050*a003);
  a146=(a135*a132);
  a144=(a143*a043);
  a146=(a146-a144);
  a147=(a048*a147);
  a146=(a146+a147);
  a147=(a146*a004);
  a145=(a145+a147);
  a147=(a145*a141);
  a140=(a140+a147);
  a147=(a017*a004);
  a144=(a065*a147);
  a017=(a017*a003);
  a138=(a061*a017);
  a144=(a144+a138);
  a138=(a022*a003);
  a137=(a010*a004);
  a138=(a138+a137);
  a063=(a063*a138);
  a144=(a144-a063);
  a144=(a144/a062);
  a063=(a144*a069);
  a137=(a060*a138);
  a063=(a063+a137);
  a137=(a002*a017);
  a063=(a063+a137);
  a137=(a063*a003);
  a139=(a002*a147);
  a040=(a144*a059);
  a139=(a139-a040);
  a138=(a057*a138);
  a139=(a139-a138);
  a138=(a139*a004);
  a137=(a137+a138);
  a138=(a137*a148);
  a140=(a140+a138);
  a138=(a140/a075);
  a040=(a140*a072);
  a142=(a142*a015);
  a083=(a083*a025);
  a142=(a142+a083);
  a149=(a128*a149);
  a091=(a091*a071);
  a149=(a149-a091);
  a018=(a013*a018);
  a149=(a149-a018);
  a149=(a149*a006);
  a142=(a142-a149);
  a149=(a035*a007);
  a142=(a142-a149);
  a149=(a031*a023);
  a142=(a142-a149);
  a028=(a028*a014);
  a142=(a142-a028);
  a028=(a142*a070);
  a146=(a146*a025);
  a050=(a050*a015);
  a146=(a146-a050);
  a042=(a048*a042);
  a143=(a143*a073);
  a042=(a042-a143);
  a132=(a045*a132);
  a042=(a042-a132);
  a042=(a042*a006);
  a146=(a146-a042);
  a042=(a055*a007);
  a146=(a146-a042);
  a042=(a052*a023);
  a146=(a146-a042);
  a038=(a038*a014);
  a146=(a146-a038);
  a038=(a146*a037);
  a028=(a028+a038);
  a139=(a139*a025);
  a063=(a063*a015);
  a139=(a139-a063);
  a144=(a144*a064);
  a017=(a057*a017);
  a144=(a144+a017);
  a147=(a060*a147);
  a144=(a144+a147);
  a144=(a144*a006);
  a139=(a139+a144);
  a144=(a034*a007);
  a139=(a139-a144);
  a144=(a067*a023);
  a139=(a139-a144);
  a056=(a056*a014);
  a139=(a139-a056);
  a056=(a139*a100);
  a028=(a028+a056);
  a056=(a028*a036);
  a040=(a040+a056);
  a146=(a146*a053);
  a139=(a139*a068);
  a146=(a146+a139);
  a020=(a020*a076);
  a146=(a146+a020);
  a145=(a145*a078);
  a146=(a146+a145);
  a137=(a137*a079);
  a146=(a146+a137);
  a142=(a142*a001);
  a146=(a146+a142);
  a142=(a074*a146);
  a040=(a040-a142);
  a040=(a040/a026);
  a142=(a040*a036);
  a138=(a138-a142);
  a138=(a138*a008);
  a142=(a086*a090);
  a138=(a138-a142);
  a142=(a040*a077);
  a137=(a146/a075);
  a142=(a142-a137);
  a137=(a142*a005);
  a138=(a138+a137);
  a138=(a138*a111);
  a137=PMPM_R(5.0000000000000000e-01);
  a092=(a137*a092);
  a092=(a092*a101);
  a101=(a094*a098);
  a101=(a101/a099);
  a129=(a101*a129);
  a099=(a094*a105);
  a099=(a099/a106);
  a106=(a136*a102);
  a106=(a106-a103);
  a145=(a106*a023);
  a020=(a099*a145);
  a129=(a129+a020);
  a020=(a094*a109);
  a020=(a020/a110);
  a108=(a136*a108);
  a108=(a108+a107);
  a108=(a108*a014);
  a014=(a020*a108);
  a129=(a129+a014);
  a129=(a092*a129);
  a138=(a138+a129);
  a129=(a028*a115);
  a138=(a138+a129);
  a129=(a146*a117);
  a138=(a138+a129);
  a011=(a011-a138);
  a145=(a145*a119);
  a011=(a011+a145);
  a108=(a108*a120);
  a011=(a011-a108);
  a108=(a077*a090);
  a145=(a108*a116);
  a011=(a011-a145);
  res[1][3]=a011;
  a137=(a137*a124);
  a137=(a137*a126);
  a126=(a094*a097);
  a126=(a126/a125);
  a125=(a003*a081);
  a007=(a125*a007);
  a124=(a126*a007);
  a094=(a094*a104);
  a094=(a094/a127);
  a081=(a004*a081);
  a023=(a081*a023);
  a127=(a094*a023);
  a124=(a124+a127);
  a124=(a137*a124);
  a142=(a142*a008);
  a127=(a121*a090);
  a142=(a142+a127);
  a028=(a028/a075);
  a040=(a040*a072);
  a028=(a028-a040);
  a028=(a028*a005);
  a142=(a142+a028);
  a142=(a142*a093);
  a124=(a124-a142);
  a146=(a146*a115);
  a124=(a124-a146);
  a140=(a140*a117);
  a124=(a124-a140);
  a007=(a007*a118);
  a124=(a124+a007);
  a023=(a023*a119);
  a124=(a124-a023);
  a023=(a036*a090);
  a007=(a023*a116);
  a124=(a124-a007);
  res[1][4]=a124;
  res[1][5]=a032;
  a124=(a015*a004);
  a124=(a124*a087);
  a123=(a123*a025);
  a124=(a124-a123);
  a123=(a101*a124);
  a106=(a106*a015);
  a007=(a025*a003);
  a007=(a007*a087);
  a106=(a106+a007);
  a007=(a099*a106);
  a123=(a123+a007);
  a123=(a092*a123);
  a027=(a027*a012);
  a029=(a029*a024);
  a027=(a027-a029);
  a027=(a027/a021);
  a033=(a027*a033);
  a016=(a016/a030);
  a033=(a033+a016);
  a016=(a033*a003);
  a019=(a027*a019);
  a000=(a000*a024);
  a019=(a019+a000);
  a000=(a019*a004);
  a016=(a016-a000);
  a000=(a035*a004);
  a016=(a016-a000);
  a000=(a031*a003);
  a016=(a016-a000);
  a133=(a133*a016);
  a046=(a046*a039);
  a049=(a049*a044);
  a046=(a046-a049);
  a046=(a046/a047);
  a054=(a046*a054);
  a041=(a041/a051);
  a054=(a054+a041);
  a041=(a054*a003);
  a043=(a046*a043);
  a135=(a135*a044);
  a043=(a043+a135);
  a135=(a043*a004);
  a041=(a041-a135);
  a135=(a055*a004);
  a041=(a041-a135);
  a135=(a052*a003);
  a041=(a041-a135);
  a141=(a141*a041);
  a133=(a133+a141);
  a061=(a061*a010);
  a065=(a065*a022);
  a061=(a061-a065);
  a061=(a061/a062);
  a069=(a061*a069);
  a058=(a058/a066);
  a069=(a069+a058);
  a058=(a069*a003);
  a059=(a061*a059);
  a002=(a002*a022);
  a059=(a059+a002);
  a002=(a059*a004);
  a058=(a058-a002);
  a002=(a034*a004);
  a058=(a058-a002);
  a002=(a067*a003);
  a058=(a058-a002);
  a148=(a148*a058);
  a133=(a133+a148);
  a148=(a133/a075);
  a002=(a133*a072);
  a027=(a027*a071);
  a128=(a128*a024);
  a027=(a027+a128);
  a013=(a013*a012);
  a027=(a027+a013);
  a027=(a027*a006);
  a033=(a033*a015);
  a019=(a019*a025);
  a033=(a033+a019);
  a027=(a027-a033);
  a035=(a035*a025);
  a027=(a027-a035);
  a031=(a031*a015);
  a027=(a027+a031);
  a070=(a070*a027);
  a052=(a052*a015);
  a054=(a054*a015);
  a043=(a043*a025);
  a054=(a054+a043);
  a048=(a048*a039);
  a046=(a046*a073);
  a048=(a048-a046);
  a045=(a045*a044);
  a048=(a048+a045);
  a048=(a048*a006);
  a054=(a054+a048);
  a055=(a055*a025);
  a054=(a054+a055);
  a052=(a052-a054);
  a037=(a037*a052);
  a070=(a070+a037);
  a067=(a067*a015);
  a069=(a069*a015);
  a059=(a059*a025);
  a069=(a069+a059);
  a060=(a060*a022);
  a061=(a061*a064);
  a057=(a057*a010);
  a061=(a061+a057);
  a060=(a060-a061);
  a060=(a060*a006);
  a069=(a069+a060);
  a034=(a034*a025);
  a069=(a069+a034);
  a067=(a067-a069);
  a100=(a100*a067);
  a070=(a070+a100);
  a100=(a070*a036);
  a002=(a002+a100);
  a053=(a053*a052);
  a068=(a068*a067);
  a053=(a053+a068);
  a076=(a076*a016);
  a053=(a053+a076);
  a078=(a078*a041);
  a053=(a053+a078);
  a079=(a079*a058);
  a053=(a053+a079);
  a001=(a001*a027);
  a053=(a053+a001);
  a074=(a074*a053);
  a002=(a002-a074);
  a002=(a002/a026);
  a026=(a002*a036);
  a148=(a148-a026);
  a148=(a148*a008);
  a026=(a002*a077);
  a074=(a053/a075);
  a026=(a026-a074);
  a074=(a026*a005);
  a148=(a148+a074);
  a148=(a148*a111);
  a123=(a123-a148);
  a148=(a070*a115);
  a123=(a123-a148);
  a148=(a053*a117);
  a123=(a123-a148);
  a124=(a124*a118);
  a123=(a123-a124);
  a106=(a106*a119);
  a123=(a123-a106);
  res[1][6]=a123;
  a103=(a136*a103);
  a103=(a103-a102);
  a103=(a103*a003);
  a081=(a081*a015);
  a103=(a103+a081);
  a081=(a103*a119);
  a026=(a026*a008);
  a070=(a070/a075);
  a002=(a002*a072);
  a070=(a070-a002);
  a070=(a070*a005);
  a026=(a026+a070);
  a026=(a026*a093);
  a136=(a136*a096);
  a095=(a095+a136);
  a095=(a095*a004);
  a125=(a125*a025);
  a095=(a095-a125);
  a125=(a126*a095);
  a103=(a094*a103);
  a125=(a125+a103);
  a125=(a137*a125);
  a026=(a026+a125);
  a053=(a053*a115);
  a026=(a026+a053);
  a133=(a133*a117);
  a026=(a026+a133);
  a095=(a095*a118);
  a026=(a026+a095);
  a081=(a081-a026);
  res[1][7]=a081;
  res[1][8]=a032;
  a081=casadi_sq(a015);
  a026=(a081*a118);
  a081=(a101*a081);
  a095=casadi_sq(a025);
  a133=(a099*a095);
  a081=(a081+a133);
  a133=casadi_sq(a006);
  a117=(a020*a133);
  a081=(a081-a117);
  a081=(a092*a081);
  a117=(a080*a111);
  a081=(a081+a117);
  a081=(a081+a089);
  a117=(a072*a114);
  a081=(a081+a117);
  a026=(a026-a081);
  a095=(a095*a119);
  a026=(a026+a095);
  a133=(a120*a133);
  a026=(a026+a133);
  res[2][0]=a026;
  a026=(a086*a093);
  a015=(a015*a003);
  a133=(a126*a015);
  a025=(a025*a004);
  a095=(a094*a025);
  a133=(a133+a095);
  a133=(a137*a133);
  a026=(a026-a133);
  a026=(a026-a134);
  a114=(a077*a114);
  a026=(a026-a114);
  a133=(a015*a118);
  a026=(a026-a133);
  a095=(a025*a119);
  a026=(a026+a095);
  res[2][1]=a026;
  res[2][2]=a032;
  a026=(a086*a111);
  a099=(a099*a025);
  a101=(a101*a015);
  a099=(a099-a101);
  a099=(a092*a099);
  a026=(a026-a099);
  a026=(a026-a108);
  a099=(a077*a116);
  a026=(a026-a099);
  a026=(a026-a133);
  a026=(a026+a095);
  res[2][3]=a026;
  a003=casadi_sq(a003);
  a118=(a118*a003);
  a004=casadi_sq(a004);
  a094=(a094*a004);
  a126=(a126*a003);
  a094=(a094-a126);
  a137=(a137*a094);
  a094=(a121*a093);
  a137=(a137+a094);
  a137=(a137+a023);
  a116=(a036*a116);
  a137=(a137+a116);
  a118=(a118-a137);
  a119=(a119*a004);
  a118=(a118+a119);
  res[2][4]=a118;
  res[2][5]=a032;
  a020=(a020*a006);
  a092=(a092*a020);
  a120=(a120*a006);
  a092=(a092+a120);
  a092=(-a092);
  res[2][6]=a092;
  res[2][7]=a032;
  res[2][8]=a032;
  res[3][0]=a098;
  a092=(-a097);
  res[3][1]=a092;
  res[3][2]=a032;
  res[3][3]=a105;
  res[3][4]=a104;
  res[3][5]=a032;
  a092=(-a109);
  res[3][6]=a092;
  res[3][7]=a032;
  res[3][8]=a032;
  a092=PMPM_R(1.);
  res[3][9]=a092;
  res[3][10]=a032;
  res[3][11]=a032;
  res[3][12]=a032;
  res[3][13]=a092;
  res[3][14]=a032;
  a092=arg[6][0];
  a072=(a072*a092);
  a090=(a090*a088);
  a090=(a090+a113);
  a088=(a086*a090);
  a084=(a084*a082);
  a084=(a084+a112);
  a080=(a080*a084);
  a088=(a088-a080);
  a088=(a088*a111);
  a072=(a072-a088);
  a088=arg[6][1];
  a111=(a077*a088);
  a072=(a072+a111);
  a089=(a089*a112);
  a072=(a072+a089);
  a108=(a108*a113);
  a072=(a072+a108);
  a117=(a117*a084);
  a072=(a072+a117);
  a099=(a099*a090);
  a072=(a072+a099);
  res[4][0]=a072;
  a077=(a077*a092);
  a086=(a086*a084);
  a121=(a121*a090);
  a086=(a086-a121);
  a086=(a086*a093);
  a077=(a077-a086);
  a036=(a036*a088);
  a077=(a077+a036);
  a134=(a134*a112);
  a077=(a077+a134);
  a023=(a023*a113);
  a077=(a077+a023);
  a114=(a114*a084);
  a077=(a077+a114);
  a116=(a116*a090);
  a077=(a077+a116);
  res[4][1]=a077;
  res[4][2]=a032;
  res[5][0]=a008;
  res[5][1]=a005;
  a005=(a122*a097);
  a008=(a085*a098);
  a005=(a005-a008);
  res[6][0]=a005;
  a005=(a085*a105);
  a008=(a122*a104);
  a005=(a005+a008);
  a005=(-a005);
  res[6][1]=a005;
  a005=(a085*a109);
  res[6][2]=a005;
  a085=(-a085);
  res[6][3]=a085;
  a122=(-a122);
  res[6][4]=a122;
  a098=(-a098);
  res[7][0]=a098;
  res[7][1]=a097;
  a105=(-a105);
  res[7][2]=a105;
  a104=(-a104);
  res[7][3]=a104;
  res[7][4]=a109;
  res[7][5]=a032;
  a109=-PMPM_R(1.);
  res[7][6]=a109;
  res[7][7]=a032;
  res[7][8]=a032;
  res[7][9]=a109;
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
  casadi_real a132, a133, a134;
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
  a021=(a010+a013);
  a022=casadi_sq(a021);
  a023=(a016*a018);
  a014=(a014*a015);
  a023=(a023+a014);
  a014=(a003*a023);
  a024=(a006*a015);
  a025=(a004*a024);
  a014=(a014+a025);
  a025=-PMPM_R(1.0000000000000001e-01);
  a026=(a014+a025);
  a027=casadi_sq(a026);
  a022=(a022+a027);
  a027=-PMPM_R(6.1232339957367663e-18);
  a028=(a019+a027);
  a029=casadi_sq(a028);
  a022=(a022+a029);
  a029=pmpm_sqrt(a022);
  a030=(a012/a029);
  a031=(a030*a016);
  a032=(a025*a010);
  a033=-PMPM_R(3.3000000000000002e-01);
  a034=(a033*a014);
  a032=(a032+a034);
  a034=(a032/a029);
  a035=(a034*a015);
  a031=(a031-a035);
  a035=casadi_sq(a031);
  a036=(a003*a035);
  a037=PMPM_R(2.9999999999999999e-02);
  a038=casadi_sq(a018);
  a038=(a037*a038);
  a036=(a036+a038);
  a038=-PMPM_R(5.0000000000000017e-02);
  a039=(a038*a017);
  a040=-PMPM_R(8.6602540378443865e-02);
  a041=(a040*a020);
  a039=(a039+a041);
  a041=(a013*a039);
  a042=(a038*a009);
  a043=(a040*a011);
  a042=(a042-a043);
  a043=(a040*a042);
  a041=(a041+a043);
  a043=(a038*a023);
  a044=(a040*a024);
  a043=(a043+a044);
  a044=PMPM_R(5.0000000000000017e-02);
  a045=(a043+a044);
  a046=casadi_sq(a045);
  a047=PMPM_R(8.6602540378443865e-02);
  a048=(a039+a047);
  a049=casadi_sq(a048);
  a046=(a046+a049);
  a049=(a042+a013);
  a050=casadi_sq(a049);
  a046=(a046+a050);
  a050=pmpm_sqrt(a046);
  a051=(a041/a050);
  a052=(a051*a016);
  a053=(a044*a042);
  a054=(a033*a043);
  a053=(a053+a054);
  a054=(a053/a050);
  a055=(a054*a015);
  a052=(a052-a055);
  a055=casadi_sq(a052);
  a056=(a003*a055);
  a036=(a036+a056);
  a056=PMPM_R(8.6602540378443837e-02);
  a057=-PMPM_R(5.0000000000000044e-02);
  a009=(a057*a009);
  a058=(a056*a011);
  a009=(a009-a058);
  a058=(a056*a009);
  a017=(a057*a017);
  a059=(a056*a020);
  a017=(a017+a059);
  a059=(a013*a017);
  a058=(a058+a059);
  a023=(a057*a023);
  a059=(a056*a024);
  a023=(a023+a059);
  a059=PMPM_R(5.0000000000000044e-02);
  a060=(a023+a059);
  a061=casadi_sq(a060);
  a062=(a009+a013);
  a063=casadi_sq(a062);
  a061=(a061+a063);
  a063=-PMPM_R(8.6602540378443837e-02);
  a064=(a017+a063);
  a065=casadi_sq(a064);
  a061=(a061+a065);
  a065=pmpm_sqrt(a061);
  a066=(a058/a065);
  a067=(a066*a016);
  a068=(a059*a009);
  a033=(a033*a023);
  a068=(a068+a033);
  a033=(a068/a065);
  a069=(a033*a015);
  a067=(a067-a069);
  a069=casadi_sq(a067);
  a070=(a003*a069);
  a036=(a036+a070);
  a070=PMPM_R(2.0000000000000000e-02);
  a071=casadi_sq(a008);
  a070=(a070*a071);
  a036=(a036+a070);
  a070=(a034*a020);
  a071=(a030*a024);
  a070=(a070+a071);
  a071=(a003*a019);
  a072=(a027*a014);
  a071=(a071+a072);
  a072=(a071/a029);
  a073=(a072*a011);
  a070=(a070-a073);
  a073=casadi_sq(a070);
  a074=(a003*a073);
  a074=(a074+a037);
  a037=(a054*a020);
  a075=(a051*a024);
  a037=(a037+a075);
  a075=(a047*a043);
  a076=(a038*a039);
  a075=(a075+a076);
  a076=(a075/a050);
  a077=(a076*a011);
  a037=(a037-a077);
  a077=casadi_sq(a037);
  a078=(a003*a077);
  a074=(a074+a078);
  a078=(a033*a020);
  a079=(a066*a024);
  a078=(a078+a079);
  a079=(a063*a023);
  a080=(a057*a017);
  a079=(a079+a080);
  a080=(a079/a065);
  a081=(a080*a011);
  a078=(a078-a081);
  a081=casadi_sq(a078);
  a082=(a003*a081);
  a074=(a074+a082);
  a082=(a074*a036);
  a083=(a003*a070);
  a084=(a031*a083);
  a085=(a003*a037);
  a086=(a052*a085);
  a084=(a084+a086);
  a086=(a003*a078);
  a087=(a067*a086);
  a084=(a084+a087);
  a087=casadi_sq(a084);
  a082=(a082-a087);
  a087=(a036/a082);
  a088=arg[1][0];
  a089=arg[5][0];
  a089=(a088-a089);
  a090=arg[4][0];
  a007=(a007-a090);
  a090=arg[12][0];
  a091=(a007*a090);
  a091=(a089+a091);
  a092=(a087*a091);
  a093=(a084/a082);
  a094=arg[1][1];
  a095=arg[5][1];
  a095=(a094-a095);
  a096=arg[4][1];
  a005=(a005-a096);
  a096=arg[12][1];
  a097=(a005*a096);
  a097=(a095+a097);
  a098=(a093*a097);
  a092=(a092-a098);
  a098=arg[12][21];
  a099=(a092/a098);
  a100=(a002*a099);
  a101=PMPM_R(9.4999999999999996e-01);
  a102=(a020*a088);
  a103=(a015*a094);
  a104=(a102-a103);
  a105=(a104*a020);
  a106=casadi_sq(a105);
  a107=PMPM_R(9.9999999999999995e-07);
  a106=(a106+a107);
  a106=pmpm_sqrt(a106);
  a108=(a101*a106);
  a109=PMPM_R(1.2012005999998500e+01);
  a110=arg[12][26];
  a109=(a109+a110);
  a108=(a108+a109);
  a109=(a024*a088);
  a110=(a016*a094);
  a111=(a109+a110);
  a112=(a111*a024);
  a113=casadi_sq(a112);
  a113=(a113+a107);
  a113=pmpm_sqrt(a113);
  a114=(a101*a113);
  a108=(a108+a114);
  a114=arg[1][2];
  a115=(a011*a088);
  a116=(a114-a115);
  a117=(a116*a011);
  a118=casadi_sq(a117);
  a118=(a118+a107);
  a118=pmpm_sqrt(a118);
  a119=(a101*a118);
  a108=(a108+a119);
  a100=(a100*a108);
  a006=(a006*a094);
  a119=-PMPM_R(2.);
  a115=(a119*a115);
  a115=(a115+a114);
  a115=(a006*a115);
  a120=arg[2][2];
  a120=(a011*a120);
  a115=(a115+a120);
  a120=arg[2][0];
  a121=casadi_sq(a011);
  a121=(a120*a121);
  a115=(a115-a121);
  a121=(a101*a117);
  a121=(a115*a121);
  a121=(a121/a118);
  a118=(a020*a015);
  a122=arg[2][1];
  a123=(a118*a122);
  a124=(a011*a094);
  a125=(a124*a016);
  a126=(a024*a114);
  a125=(a125+a126);
  a126=(a119*a102);
  a126=(a103+a126);
  a126=(a125*a126);
  a123=(a123-a126);
  a126=casadi_sq(a020);
  a126=(a126*a120);
  a123=(a123-a126);
  a126=(a016*a114);
  a127=(a020*a126);
  a127=(a127*a094);
  a123=(a123+a127);
  a127=(a101*a105);
  a127=(a123*a127);
  a127=(a127/a106);
  a106=(a020*a114);
  a124=(a124*a015);
  a106=(a106-a124);
  a124=(a119*a109);
  a124=(a124-a110);
  a124=(a106*a124);
  a128=(a024*a016);
  a129=(a128*a122);
  a124=(a124-a129);
  a129=casadi_sq(a024);
  a129=(a129*a120);
  a124=(a124-a129);
  a129=(a015*a114);
  a130=(a024*a129);
  a130=(a130*a094);
  a124=(a124+a130);
  a130=(a101*a112);
  a130=(a124*a130);
  a130=(a130/a113);
  a127=(a127+a130);
  a121=(a121-a127);
  a100=(a100*a121);
  a121=arg[6][0];
  a127=(a120-a121);
  a089=(a089*a090);
  a130=(a127+a089);
  a087=(a087*a130);
  a113=arg[6][1];
  a131=(a122-a113);
  a095=(a095*a096);
  a132=(a131+a095);
  a133=(a093*a132);
  a087=(a087-a133);
  a133=(a014*a104);
  a134=(a019*a111);
  a133=(a133-a134);
  a134=(a133/a029);
  a004=(a004*a134);
  a021=(a021/a029);
  a133=(a133*a021);
  a026=(a026/a029);
  a019=(a019*a116);
  a021=(a010*a104);
  a019=(a019-a021);
  a026=(a026*a019);
  a133=(a133+a026);
  a028=(a028/a029);
  a010=(a010*a111);
  a014=(a014*a116);
  a010=(a010-a014);
  a028=(a028*a010);
  a133=(a133+a028);
  a133=(a133/a022);
  a012=(a133*a012);
  a004=(a004-a012);
  a012=(a013/a029);
  a022=(a012*a010);
  a004=(a004+a022);
  a022=(a004*a016);
  a025=(a025*a134);
  a032=(a133*a032);
  a025=(a025-a032);
  a012=(a012*a019);
  a025=(a025-a012);
  a012=(a025*a015);
  a022=(a022-a012);
  a012=(a034*a126);
  a022=(a022-a012);
  a012=(a030*a129);
  a022=(a022-a012);
  a012=PMPM_R(2.0000000000000001e-01);
  a032=(a012*a031);
  a032=(a022*a032);
  a134=PMPM_R(5.9999999999999998e-02);
  a134=(a134*a018);
  a028=(a008*a088);
  a134=(a134*a028);
  a032=(a032-a134);
  a134=(a043*a104);
  a028=(a039*a111);
  a134=(a134-a028);
  a028=(a134/a050);
  a040=(a040*a028);
  a045=(a045/a050);
  a039=(a039*a116);
  a014=(a042*a104);
  a039=(a039-a014);
  a045=(a045*a039);
  a048=(a048/a050);
  a042=(a042*a111);
  a043=(a043*a116);
  a042=(a042-a043);
  a048=(a048*a042);
  a045=(a045+a048);
  a049=(a049/a050);
  a134=(a134*a049);
  a045=(a045+a134);
  a045=(a045/a046);
  a041=(a045*a041);
  a040=(a040-a041);
  a041=(a013/a050);
  a046=(a041*a042);
  a040=(a040+a046);
  a046=(a040*a016);
  a044=(a044*a028);
  a053=(a045*a053);
  a044=(a044-a053);
  a041=(a041*a039);
  a044=(a044-a041);
  a041=(a044*a015);
  a046=(a046-a041);
  a041=(a054*a126);
  a046=(a046-a041);
  a041=(a051*a129);
  a046=(a046-a041);
  a041=(a012*a052);
  a041=(a046*a041);
  a032=(a032+a041);
  a041=(a023*a104);
  a053=(a017*a111);
  a041=(a041-a053);
  a053=(a041/a065);
  a056=(a056*a053);
  a060=(a060/a065);
  a017=(a017*a116);
  a028=(a009*a104);
  a017=(a017-a028);
  a060=(a060*a017);
  a062=(a062/a065);
  a041=(a041*a062);
  a060=(a060+a041);
  a064=(a064/a065);
  a009=(a009*a111);
  a023=(a023*a116);
  a009=(a009-a023);
  a064=(a064*a009);
  a060=(a060+a064);
  a060=(a060/a061);
  a058=(a060*a058);
  a056=(a056-a058);
  a013=(a013/a065);
  a058=(a013*a009);
  a056=(a056+a058);
  a058=(a056*a016);
  a059=(a059*a053);
  a068=(a060*a068);
  a059=(a059-a068);
  a013=(a013*a017);
  a059=(a059-a013);
  a013=(a059*a015);
  a058=(a058-a013);
  a013=(a033*a126);
  a058=(a058-a013);
  a013=(a066*a129);
  a058=(a058-a013);
  a013=(a012*a067);
  a013=(a058*a013);
  a032=(a032+a013);
  a013=PMPM_R(4.0000000000000001e-02);
  a013=(a013*a008);
  a018=(a018*a088);
  a013=(a013*a018);
  a032=(a032+a013);
  a013=(a032/a082);
  a018=(a032*a074);
  a025=(a025*a020);
  a004=(a004*a024);
  a025=(a025+a004);
  a010=(a003*a010);
  a010=(a010/a029);
  a133=(a133*a071);
  a010=(a010-a133);
  a027=(a027*a019);
  a027=(a027/a029);
  a010=(a010+a027);
  a010=(a010*a011);
  a025=(a025-a010);
  a034=(a034*a125);
  a025=(a025-a034);
  a030=(a030*a106);
  a025=(a025+a030);
  a030=(a072*a006);
  a025=(a025-a030);
  a030=(a012*a070);
  a030=(a025*a030);
  a044=(a044*a020);
  a040=(a040*a024);
  a044=(a044+a040);
  a047=(a047*a039);
  a047=(a047/a050);
  a045=(a045*a075);
  a047=(a047-a045);
  a038=(a038*a042);
  a038=(a038/a050);
  a047=(a047+a038);
  a047=(a047*a011);
  a044=(a044-a047);
  a054=(a054*a125);
  a044=(a044-a054);
  a051=(a051*a106);
  a044=(a044+a051);
  a051=(a076*a006);
  a044=(a044-a051);
  a051=(a012*a037);
  a051=(a044*a051);
  a030=(a030+a051);
  a059=(a059*a020);
  a056=(a056*a024);
  a059=(a059+a056);
  a063=(a063*a017);
  a063=(a063/a065);
  a060=(a060*a079);
  a063=(a063-a060);
  a057=(a057*a009);
  a057=(a057/a065);
  a063=(a063+a057);
  a063=(a063*a011);
  a059=(a059-a063);
  a033=(a033*a125);
  a059=(a059-a033);
  a066=(a066*a106);
  a059=(a059+a066);
  a006=(a080*a006);
  a059=(a059-a006);
  a012=(a012*a078);
  a012=(a059*a012);
  a030=(a030+a012);
  a012=(a030*a036);
  a018=(a018+a012);
  a012=(a119*a084);
  a083=(a022*a083);
  a085=(a046*a085);
  a083=(a083+a085);
  a086=(a058*a086);
  a083=(a083+a086);
  a086=(a003*a031);
  a086=(a025*a086);
  a083=(a083+a086);
  a086=(a003*a052);
  a086=(a044*a086);
  a083=(a083+a086);
  a003=(a003*a067);
  a003=(a059*a003);
  a083=(a083+a003);
  a012=(a012*a083);
  a018=(a018+a012);
  a012=casadi_sq(a082);
  a018=(a018/a012);
  a012=(a018*a036);
  a013=(a013-a012);
  a013=(a013*a091);
  a087=(a087+a013);
  a013=(a018*a084);
  a012=(a083/a082);
  a013=(a013-a012);
  a012=(a013*a097);
  a087=(a087+a012);
  a012=PMPM_R(2.5000000000000000e-01);
  a108=casadi_sq(a108);
  a108=(a012*a108);
  a098=(a108/a098);
  a087=(a087*a098);
  a100=(a100-a087);
  a087=PMPM_R(6.);
  a098=arg[8][3];
  a003=(a087<=a098);
  a086=arg[11][0];
  a085=arg[12][10];
  a085=(a086*a085);
  a085=(a092*a085);
  a006=(-a085);
  a066=casadi_fmax(a001,a006);
  a003=(a003?a066:0);
  a066=-PMPM_R(6.);
  a033=(a098<=a066);
  a006=casadi_fmin(a001,a006);
  a033=(a033?a006:0);
  a003=(a003+a033);
  a003=(a003+a085);
  a100=(a100-a003);
  a085=arg[7][0];
  a033=(a074*a085);
  a100=(a100+a033);
  a033=arg[7][1];
  a006=(a084*a033);
  a100=(a100+a006);
  a006=arg[12][2];
  a063=(a091*a006);
  a089=(a089-a121);
  a121=(a063+a089);
  a011=(a030*a121);
  a100=(a100-a011);
  a011=arg[12][3];
  a057=(a097*a011);
  a095=(a095-a113);
  a113=(a057+a095);
  a009=(a083*a113);
  a100=(a100-a009);
  a127=(a127*a090);
  a090=(a074*a127);
  a100=(a100-a090);
  a006=(a130*a006);
  a090=(a074*a006);
  a100=(a100-a090);
  a131=(a131*a096);
  a096=(a084*a131);
  a100=(a100-a096);
  a011=(a132*a011);
  a096=(a084*a011);
  a100=(a100-a096);
  a096=arg[8][0];
  a123=(a123*a096);
  a100=(a100-a123);
  a123=arg[8][1];
  a124=(a124*a123);
  a100=(a100-a124);
  a124=arg[8][2];
  a115=(a115*a124);
  a100=(a100-a115);
  a115=(a074/a082);
  a090=(a115*a097);
  a009=(a093*a091);
  a090=(a090-a009);
  a104=(a104*a015);
  a009=(a090*a104);
  a060=(a092*a105);
  a009=(a009-a060);
  a060=arg[12][7];
  a060=(a086*a060);
  a009=(a009*a060);
  a060=(a000<=a096);
  a079=casadi_fmax(a001,a009);
  a060=(a060?a079:0);
  a079=PMPM_R(5.0000000000000003e-02);
  a017=(a096<=a079);
  a056=casadi_fmin(a001,a009);
  a017=(a017?a056:0);
  a060=(a060+a017);
  a009=(a009-a060);
  a060=(a009*a105);
  a100=(a100+a060);
  a060=(a000<=a123);
  a017=(a092*a112);
  a111=(a111*a016);
  a056=(a090*a111);
  a017=(a017+a056);
  a056=arg[12][8];
  a056=(a086*a056);
  a017=(a017*a056);
  a056=(-a017);
  a024=casadi_fmax(a001,a056);
  a060=(a060?a024:0);
  a024=(a123<=a079);
  a056=casadi_fmin(a001,a056);
  a024=(a024?a056:0);
  a060=(a060+a024);
  a060=(a060+a017);
  a017=(a060*a112);
  a100=(a100-a017);
  a017=(a092*a117);
  a024=arg[12][9];
  a024=(a086*a024);
  a017=(a017*a024);
  a024=(a000<=a124);
  a056=casadi_fmax(a001,a017);
  a024=(a024?a056:0);
  a056=(a124<=a079);
  a020=casadi_fmin(a001,a017);
  a056=(a056?a020:0);
  a024=(a024+a056);
  a017=(a017-a024);
  a024=(a017*a117);
  a100=(a100-a024);
  a024=-PMPM_R(2.5000000000000000e-01);
  a056=PMPM_R(8473.);
  a020=PMPM_R(3.3333333333333335e+00);
  a051=PMPM_R(3.5999999999999999e-01);
  a029=(a051-a029);
  a054=(a020*a029);
  a047=casadi_sq(a054);
  a047=(a056*a047);
  a038=-PMPM_R(2.9500000000000000e+01);
  a047=(a047+a038);
  a042=-PMPM_R(10440.);
  a045=(a042*a029);
  a047=(a047+a045);
  a045=PMPM_R(4.2700000000000004e-03);
  a054=(a000-a054);
  a075=casadi_sq(a054);
  a039=(a045*a075);
  a040=-PMPM_R(1.6999999999999999e-03);
  a039=(a039+a040);
  a034=arg[3][0];
  a010=(a039*a034);
  a047=(a047+a010);
  a010=(a070*a047);
  a050=(a051-a050);
  a027=(a020*a050);
  a019=casadi_sq(a027);
  a019=(a056*a019);
  a019=(a019+a038);
  a133=(a042*a050);
  a019=(a019+a133);
  a027=(a000-a027);
  a133=casadi_sq(a027);
  a071=(a045*a133);
  a071=(a071+a040);
  a004=arg[3][1];
  a008=(a071*a004);
  a019=(a019+a008);
  a008=(a037*a019);
  a010=(a010+a008);
  a051=(a051-a065);
  a020=(a020*a051);
  a065=casadi_sq(a020);
  a056=(a056*a065);
  a056=(a056+a038);
  a038=(a042*a051);
  a056=(a056+a038);
  a020=(a000-a020);
  a038=casadi_sq(a020);
  a045=(a045*a038);
  a045=(a045+a040);
  a040=arg[3][2];
  a065=(a045*a040);
  a056=(a056+a065);
  a065=(a078*a056);
  a010=(a010+a065);
  a099=(a099*a108);
  a108=(a098-a099);
  a065=(a074*a089);
  a108=(a108-a065);
  a065=(a084*a095);
  a108=(a108-a065);
  a065=(a074*a063);
  a108=(a108-a065);
  a065=(a084*a057);
  a108=(a108-a065);
  a105=(a105*a096);
  a108=(a108+a105);
  a112=(a112*a123);
  a108=(a108+a112);
  a117=(a117*a124);
  a108=(a108-a117);
  a117=(a010-a108);
  a112=(a024*a117);
  a105=PMPM_R(3.9999999999999991e-01);
  a065=(a070*a088);
  a072=(a072*a114);
  a065=(a065+a072);
  a072=(a031*a094);
  a065=(a065+a072);
  a072=PMPM_R(4.9377420114420281e-03);
  a008=(a072*a075);
  a068=-PMPM_R(1.9600732691729883e-03);
  a008=(a008+a068);
  a008=(a065*a008);
  a053=PMPM_R(5.8802198075189646e-04);
  a061=(a053*a054);
  a064=-PMPM_R(8.3972065213075830e-01);
  a075=(a064*a075);
  a075=(a075+a000);
  a061=(a061*a075);
  a075=PMPM_R(1.0000000000000001e-05);
  a061=(a061+a075);
  a008=(a008/a061);
  a023=PMPM_R(101325.);
  a116=(a023+a034);
  a008=(a008*a116);
  a008=(a008*a039);
  a041=(a008*a070);
  a062=casadi_sq(a041);
  a062=(a062+a107);
  a062=pmpm_sqrt(a062);
  a062=(a105*a062);
  a028=PMPM_R(6.0660029999992510e+01);
  a134=arg[12][28];
  a134=(a028+a134);
  a062=(a062+a134);
  a134=(a037*a088);
  a076=(a076*a114);
  a134=(a134+a076);
  a076=(a052*a094);
  a134=(a134+a076);
  a076=(a072*a133);
  a076=(a076+a068);
  a076=(a134*a076);
  a049=(a053*a027);
  a133=(a064*a133);
  a133=(a133+a000);
  a049=(a049*a133);
  a049=(a049+a075);
  a076=(a076/a049);
  a133=(a023+a004);
  a076=(a076*a133);
  a076=(a076*a071);
  a048=(a076*a037);
  a043=casadi_sq(a048);
  a043=(a043+a107);
  a043=pmpm_sqrt(a043);
  a043=(a105*a043);
  a062=(a062+a043);
  a043=(a078*a088);
  a080=(a080*a114);
  a043=(a043+a080);
  a094=(a067*a094);
  a043=(a043+a094);
  a072=(a072*a038);
  a072=(a072+a068);
  a072=(a043*a072);
  a053=(a053*a020);
  a064=(a064*a038);
  a064=(a064+a000);
  a053=(a053*a064);
  a053=(a053+a075);
  a072=(a072/a053);
  a075=(a023+a040);
  a072=(a072*a075);
  a072=(a072*a045);
  a064=(a072*a078);
  a038=casadi_sq(a064);
  a038=(a038+a107);
  a038=pmpm_sqrt(a038);
  a038=(a105*a038);
  a062=(a062+a038);
  a038=PMPM_R(1.6949202722427024e-05);
  a068=PMPM_R(8.4134049999999988e+04);
  a061=(a068/a061);
  a094=casadi_sq(a061);
  a080=casadi_sq(a039);
  a094=(a094*a080);
  a080=(a038*a094);
  a073=(a073*a080);
  a073=(a073+a107);
  a073=pmpm_sqrt(a073);
  a073=(a105*a073);
  a062=(a062+a073);
  a049=(a068/a049);
  a073=casadi_sq(a049);
  a114=casadi_sq(a071);
  a073=(a073*a114);
  a114=(a038*a073);
  a077=(a077*a114);
  a077=(a077+a107);
  a077=pmpm_sqrt(a077);
  a077=(a105*a077);
  a062=(a062+a077);
  a068=(a068/a053);
  a053=casadi_sq(a068);
  a077=casadi_sq(a045);
  a053=(a053*a077);
  a038=(a038*a053);
  a081=(a081*a038);
  a081=(a081+a107);
  a081=pmpm_sqrt(a081);
  a081=(a105*a081);
  a062=(a062+a081);
  a062=casadi_sq(a062);
  a112=(a112*a062);
  a062=arg[12][23];
  a112=(a112/a062);
  a062=(a100+a112);
  a081=arg[9][6];
  a062=(a062-a081);
  a025=(a025*a047);
  a044=(a044*a019);
  a025=(a025+a044);
  a059=(a059*a056);
  a025=(a025+a059);
  a059=PMPM_R(1.8828888888888891e+05);
  a029=(a059*a029);
  a029=(a029+a042);
  a044=-PMPM_R(2.8466666666666671e-02);
  a054=(a044*a054);
  a054=(a054*a034);
  a029=(a029+a054);
  a065=(a065*a029);
  a029=(a065*a070);
  a025=(a025+a029);
  a050=(a059*a050);
  a050=(a050+a042);
  a027=(a044*a027);
  a027=(a027*a004);
  a050=(a050+a027);
  a134=(a134*a050);
  a050=(a134*a037);
  a025=(a025+a050);
  a059=(a059*a051);
  a059=(a059+a042);
  a044=(a044*a020);
  a044=(a044*a040);
  a059=(a059+a044);
  a043=(a043*a059);
  a059=(a043*a078);
  a025=(a025+a059);
  a062=(a062-a025);
  a062=(a062-a092);
  a092=arg[9][0];
  a025=(a041*a092);
  a062=(a062+a025);
  a025=arg[9][1];
  a059=(a048*a025);
  a062=(a062+a059);
  a059=arg[9][2];
  a044=(a064*a059);
  a062=(a062+a044);
  a044=arg[12][4];
  a044=(a117*a044);
  a062=(a062-a044);
  a044=-PMPM_R(3.3333333333333331e-01);
  a040=(a044*a067);
  a020=PMPM_R(3.3333333333333331e-01);
  a042=(a020*a052);
  a051=(a040+a042);
  a050=(a051*a070);
  a027=(a020*a031);
  a040=(a040+a027);
  a004=(a040*a037);
  a050=(a050-a004);
  a027=(a027-a042);
  a042=(a027*a078);
  a050=(a050+a042);
  a051=(a051/a050);
  a051=(a062*a051);
  a042=arg[12][22];
  a004=(a090/a042);
  a002=(a002*a004);
  a029=casadi_sq(a104);
  a029=(a029+a107);
  a029=pmpm_sqrt(a029);
  a054=(a101*a029);
  a034=PMPM_R(1.2012955999998500e+01);
  a077=arg[12][27];
  a034=(a034+a077);
  a054=(a054+a034);
  a034=casadi_sq(a111);
  a034=(a034+a107);
  a034=pmpm_sqrt(a034);
  a077=(a101*a034);
  a054=(a054+a077);
  a002=(a002*a054);
  a103=(a119*a103);
  a102=(a102+a103);
  a102=(a102*a126);
  a118=(a118*a120);
  a102=(a102+a118);
  a118=casadi_sq(a015);
  a118=(a122*a118);
  a102=(a102-a118);
  a125=(a125*a015);
  a125=(a125*a088);
  a102=(a102-a125);
  a125=(a101*a104);
  a125=(a102*a125);
  a125=(a125/a029);
  a119=(a119*a110);
  a119=(a119-a109);
  a119=(a119*a129);
  a128=(a128*a120);
  a119=(a119+a128);
  a128=casadi_sq(a016);
  a122=(a122*a128);
  a119=(a119+a122);
  a106=(a106*a016);
  a106=(a106*a088);
  a119=(a119+a106);
  a101=(a101*a111);
  a101=(a119*a101);
  a101=(a101/a034);
  a125=(a125+a101);
  a002=(a002*a125);
  a115=(a115*a132);
  a093=(a093*a130);
  a115=(a115-a093);
  a013=(a013*a091);
  a115=(a115+a013);
  a030=(a030/a082);
  a018=(a018*a074);
  a030=(a030-a018);
  a030=(a030*a097);
  a115=(a115+a030);
  a054=casadi_sq(a054);
  a012=(a012*a054);
  a042=(a012/a042);
  a115=(a115*a042);
  a002=(a002-a115);
  a115=arg[8][4];
  a042=(a087<=a115);
  a054=arg[12][11];
  a054=(a086*a054);
  a054=(a090*a054);
  a030=(-a054);
  a018=casadi_fmax(a001,a030);
  a042=(a042?a018:0);
  a018=(a115<=a066);
  a030=casadi_fmin(a001,a030);
  a018=(a018?a030:0);
  a042=(a042+a018);
  a042=(a042+a054);
  a002=(a002-a042);
  a085=(a084*a085);
  a002=(a002+a085);
  a033=(a036*a033);
  a002=(a002+a033);
  a083=(a083*a121);
  a002=(a002-a083);
  a032=(a032*a113);
  a002=(a002-a032);
  a127=(a084*a127);
  a002=(a002-a127);
  a006=(a084*a006);
  a002=(a002-a006);
  a131=(a036*a131);
  a002=(a002-a131);
  a011=(a036*a011);
  a002=(a002-a011);
  a102=(a102*a096);
  a002=(a002-a102);
  a119=(a119*a123);
  a002=(a002+a119);
  a119=(a009*a104);
  a002=(a002-a119);
  a119=(a060*a111);
  a002=(a002-a119);
  a119=(a031*a047);
  a102=(a052*a019);
  a119=(a119+a102);
  a102=(a067*a056);
  a119=(a119+a102);
  a004=(a004*a012);
  a012=(a115-a004);
  a089=(a084*a089);
  a012=(a012-a089);
  a095=(a036*a095);
  a012=(a012-a095);
  a084=(a084*a063);
  a012=(a012-a084);
  a036=(a036*a057);
  a012=(a012-a036);
  a104=(a104*a096);
  a012=(a012-a104);
  a111=(a111*a123);
  a012=(a012+a111);
  a111=(a119-a012);
  a104=(a024*a111);
  a036=(a008*a031);
  a057=casadi_sq(a036);
  a057=(a057+a107);
  a057=pmpm_sqrt(a057);
  a057=(a105*a057);
  a084=arg[12][29];
  a028=(a028+a084);
  a057=(a057+a028);
  a028=(a076*a052);
  a084=casadi_sq(a028);
  a084=(a084+a107);
  a084=pmpm_sqrt(a084);
  a084=(a105*a084);
  a057=(a057+a084);
  a084=(a072*a067);
  a063=casadi_sq(a084);
  a063=(a063+a107);
  a063=pmpm_sqrt(a063);
  a063=(a105*a063);
  a057=(a057+a063);
  a035=(a035*a080);
  a035=(a035+a107);
  a035=pmpm_sqrt(a035);
  a035=(a105*a035);
  a057=(a057+a035);
  a055=(a055*a114);
  a055=(a055+a107);
  a055=pmpm_sqrt(a055);
  a055=(a105*a055);
  a057=(a057+a055);
  a069=(a069*a038);
  a069=(a069+a107);
  a069=pmpm_sqrt(a069);
  a069=(a105*a069);
  a057=(a057+a069);
  a057=casadi_sq(a057);
  a104=(a104*a057);
  a057=arg[12][24];
  a104=(a104/a057);
  a057=(a002+a104);
  a069=arg[9][7];
  a057=(a057-a069);
  a022=(a022*a047);
  a046=(a046*a019);
  a022=(a022+a046);
  a058=(a058*a056);
  a022=(a022+a058);
  a058=(a065*a031);
  a022=(a022+a058);
  a058=(a134*a052);
  a022=(a022+a058);
  a058=(a043*a067);
  a022=(a022+a058);
  a057=(a057-a022);
  a057=(a057-a090);
  a090=(a036*a092);
  a057=(a057+a090);
  a090=(a028*a025);
  a057=(a057+a090);
  a090=(a084*a059);
  a057=(a057+a090);
  a090=arg[12][5];
  a090=(a111*a090);
  a057=(a057-a090);
  a090=(a044*a078);
  a022=(a020*a037);
  a058=(a090+a022);
  a058=(a058/a050);
  a058=(a057*a058);
  a051=(a051-a058);
  a058=(a037*a067);
  a046=(a052*a078);
  a058=(a058-a046);
  a058=(a058/a050);
  a008=(a044*a008);
  a046=casadi_sq(a008);
  a046=(a046+a107);
  a046=pmpm_sqrt(a046);
  a046=(a105*a046);
  a038=PMPM_R(6.0012029999992501e+02);
  a055=arg[12][30];
  a038=(a038+a055);
  a046=(a046+a038);
  a076=(a044*a076);
  a038=casadi_sq(a076);
  a038=(a038+a107);
  a038=pmpm_sqrt(a038);
  a038=(a105*a038);
  a046=(a046+a038);
  a044=(a044*a072);
  a072=casadi_sq(a044);
  a072=(a072+a107);
  a072=pmpm_sqrt(a072);
  a072=(a105*a072);
  a046=(a046+a072);
  a072=PMPM_R(1.8832447469363360e-06);
  a094=(a072*a094);
  a094=(a094+a107);
  a094=pmpm_sqrt(a094);
  a094=(a105*a094);
  a046=(a046+a094);
  a073=(a072*a073);
  a073=(a073+a107);
  a073=pmpm_sqrt(a073);
  a073=(a105*a073);
  a046=(a046+a073);
  a072=(a072*a053);
  a072=(a072+a107);
  a072=pmpm_sqrt(a072);
  a105=(a105*a072);
  a046=(a046+a105);
  a046=casadi_sq(a046);
  a047=(a020*a047);
  a019=(a020*a019);
  a047=(a047+a019);
  a056=(a020*a056);
  a047=(a047+a056);
  a056=-PMPM_R(150.);
  a056=(a047+a056);
  a024=(a024*a056);
  a046=(a046*a024);
  a024=arg[12][25];
  a046=(a046/a024);
  a024=arg[9][8];
  a019=(a046-a024);
  a065=(a020*a065);
  a134=(a020*a134);
  a065=(a065+a134);
  a043=(a020*a043);
  a065=(a065+a043);
  a019=(a019-a065);
  a065=(a008*a092);
  a019=(a019-a065);
  a065=(a076*a025);
  a019=(a019-a065);
  a065=(a044*a059);
  a019=(a019-a065);
  a065=arg[12][6];
  a065=(a056*a065);
  a019=(a019-a065);
  a058=(a058*a019);
  a051=(a051+a058);
  a051=(a051/a061);
  a051=(a051/a039);
  a058=arg[9][3];
  a051=(a051/a058);
  a065=PMPM_R(4.1169409423049810e-06);
  a043=PMPM_R(1.7521702631525972e-07);
  a134=PMPM_R(5.2828178771717416e-01);
  a105=(a001<a051);
  a072=(a105?a116:0);
  a107=(!a105);
  a053=(a107?a023:0);
  a072=(a072+a053);
  a053=PMPM_R(581325.);
  a105=(a105?a053:0);
  a107=(a107?a116:0);
  a105=(a105+a107);
  a072=(a072/a105);
  a072=casadi_fmax(a134,a072);
  a072=casadi_fmin(a000,a072);
  a107=PMPM_R(7.1428571428571430e-01);
  a116=pmpm_pow(a072,a107);
  a072=(a072/a116);
  a072=(a000-a072);
  a072=pmpm_sqrt(a072);
  a073=PMPM_R(1.5617376188860607e-01);
  a116=(a073*a116);
  a072=(a072*a116);
  a072=(a043*a072);
  a072=(a072*a105);
  a072=casadi_fmax(a065,a072);
  a105=(a051/a072);
  a116=casadi_fmax(a001,a105);
  a116=casadi_fmin(a000,a116);
  res[0][0]=a116;
  a094=(a020*a070);
  a090=(a090+a094);
  a090=(a090/a050);
  a090=(a057*a090);
  a040=(a040/a050);
  a040=(a062*a040);
  a090=(a090-a040);
  a040=(a031*a078);
  a038=(a070*a067);
  a040=(a040-a038);
  a040=(a040/a050);
  a040=(a040*a019);
  a090=(a090+a040);
  a090=(a090/a049);
  a090=(a090/a071);
  a040=arg[9][4];
  a090=(a090/a040);
  a038=(a001<a090);
  a055=(a038?a133:0);
  a114=(!a038);
  a035=(a114?a023:0);
  a055=(a055+a035);
  a038=(a038?a053:0);
  a114=(a114?a133:0);
  a038=(a038+a114);
  a055=(a055/a038);
  a055=casadi_fmax(a134,a055);
  a055=casadi_fmin(a000,a055);
  a114=pmpm_pow(a055,a107);
  a055=(a055/a114);
  a055=(a000-a055);
  a055=pmpm_sqrt(a055);
  a114=(a073*a114);
  a055=(a055*a114);
  a055=(a043*a055);
  a055=(a055*a038);
  a055=casadi_fmax(a065,a055);
  a038=(a090/a055);
  a114=casadi_fmax(a001,a038);
  a114=casadi_fmin(a000,a114);
  res[0][1]=a114;
  a027=(a027/a050);
  a062=(a062*a027);
  a022=(a022-a094);
  a022=(a022/a050);
  a057=(a057*a022);
  a062=(a062+a057);
  a057=(a070*a052);
  a022=(a031*a037);
  a057=(a057-a022);
  a057=(a057/a050);
  a057=(a057*a019);
  a062=(a062+a057);
  a062=(a062/a068);
  a062=(a062/a045);
  a057=arg[9][5];
  a062=(a062/a057);
  a019=(a001<a062);
  a050=(a019?a075:0);
  a022=(!a019);
  a023=(a022?a023:0);
  a050=(a050+a023);
  a019=(a019?a053:0);
  a022=(a022?a075:0);
  a019=(a019+a022);
  a050=(a050/a019);
  a134=casadi_fmax(a134,a050);
  a134=casadi_fmin(a000,a134);
  a107=pmpm_pow(a134,a107);
  a134=(a134/a107);
  a134=(a000-a134);
  a134=pmpm_sqrt(a134);
  a073=(a073*a107);
  a134=(a134*a073);
  a043=(a043*a134);
  a043=(a043*a019);
  a065=casadi_fmax(a065,a043);
  a043=(a062/a065);
  a019=casadi_fmax(a001,a043);
  a019=casadi_fmin(a000,a019);
  res[0][2]=a019;
  a105=(-a105);
  a105=casadi_fmax(a001,a105);
  a105=casadi_fmin(a000,a105);
  res[1][0]=a105;
  a038=(-a038);
  a038=casadi_fmax(a001,a038);
  a038=casadi_fmin(a000,a038);
  res[1][1]=a038;
  a043=(-a043);
  a043=casadi_fmax(a001,a043);
  a043=casadi_fmin(a000,a043);
  res[1][2]=a043;
  a134=PMPM_R(5.0000000000000001e-03);
  a009=(a134*a009);
  a009=(a009+a096);
  a009=casadi_fmax(a079,a009);
  a009=casadi_fmin(a000,a009);
  res[2][0]=a009;
  a060=(a134*a060);
  a123=(a123-a060);
  a123=casadi_fmax(a079,a123);
  a123=casadi_fmin(a000,a123);
  res[2][1]=a123;
  a017=(a134*a017);
  a017=(a017+a124);
  a079=casadi_fmax(a079,a017);
  a079=casadi_fmin(a000,a079);
  res[2][2]=a079;
  a003=(a134*a003);
  a098=(a098-a003);
  a098=casadi_fmax(a066,a098);
  a098=casadi_fmin(a087,a098);
  res[2][3]=a098;
  a042=(a134*a042);
  a115=(a115-a042);
  a066=casadi_fmax(a066,a115);
  a087=casadi_fmin(a087,a066);
  res[2][4]=a087;
  a087=PMPM_R(1.3999999999999999e+00);
  a008=(a008*a056);
  a041=(a117*a041);
  a036=(a111*a036);
  a041=(a041+a036);
  a008=(a008-a041);
  a041=arg[12][12];
  a041=(a086*a041);
  a008=(a008*a041);
  a041=(a087<=a092);
  a036=casadi_fmax(a001,a008);
  a041=(a041?a036:0);
  a036=(a092<=a000);
  a066=casadi_fmin(a001,a008);
  a036=(a036?a066:0);
  a041=(a041+a036);
  a008=(a008-a041);
  a008=(a134*a008);
  a008=(a008+a092);
  a008=casadi_fmax(a000,a008);
  a008=casadi_fmin(a087,a008);
  res[3][0]=a008;
  a076=(a076*a056);
  a048=(a117*a048);
  a028=(a111*a028);
  a048=(a048+a028);
  a076=(a076-a048);
  a048=arg[12][13];
  a048=(a086*a048);
  a076=(a076*a048);
  a048=(a087<=a025);
  a028=casadi_fmax(a001,a076);
  a048=(a048?a028:0);
  a028=(a025<=a000);
  a008=casadi_fmin(a001,a076);
  a028=(a028?a008:0);
  a048=(a048+a028);
  a076=(a076-a048);
  a076=(a134*a076);
  a076=(a076+a025);
  a076=casadi_fmax(a000,a076);
  a076=casadi_fmin(a087,a076);
  res[3][1]=a076;
  a044=(a044*a056);
  a064=(a117*a064);
  a084=(a111*a084);
  a064=(a064+a084);
  a044=(a044-a064);
  a064=arg[12][14];
  a064=(a086*a064);
  a044=(a044*a064);
  a064=(a087<=a059);
  a084=casadi_fmax(a001,a044);
  a064=(a064?a084:0);
  a084=(a059<=a000);
  a076=casadi_fmin(a001,a044);
  a084=(a084?a076:0);
  a064=(a064+a084);
  a044=(a044-a064);
  a044=(a134*a044);
  a044=(a044+a059);
  a044=casadi_fmax(a000,a044);
  a044=casadi_fmin(a087,a044);
  res[3][2]=a044;
  a061=(a061*a039);
  a039=arg[10][0];
  a061=(a061*a039);
  a070=(a070*a061);
  a070=(a117*a070);
  a031=(a031*a061);
  a031=(a111*a031);
  a070=(a070+a031);
  a061=(a020*a061);
  a061=(a056*a061);
  a070=(a070+a061);
  a061=arg[12][15];
  a061=(a086*a061);
  a070=(a070*a061);
  a061=(a087<=a058);
  a031=casadi_fmax(a001,a070);
  a061=(a061?a031:0);
  a031=(a058<=a000);
  a039=casadi_fmin(a001,a070);
  a031=(a031?a039:0);
  a061=(a061+a031);
  a070=(a070-a061);
  a070=(a134*a070);
  a070=(a070+a058);
  a070=casadi_fmax(a000,a070);
  a070=casadi_fmin(a087,a070);
  res[3][3]=a070;
  a049=(a049*a071);
  a071=arg[10][1];
  a049=(a049*a071);
  a037=(a037*a049);
  a037=(a117*a037);
  a052=(a052*a049);
  a052=(a111*a052);
  a037=(a037+a052);
  a049=(a020*a049);
  a049=(a056*a049);
  a037=(a037+a049);
  a049=arg[12][16];
  a049=(a086*a049);
  a037=(a037*a049);
  a049=(a087<=a040);
  a052=casadi_fmax(a001,a037);
  a049=(a049?a052:0);
  a052=(a040<=a000);
  a071=casadi_fmin(a001,a037);
  a052=(a052?a071:0);
  a049=(a049+a052);
  a037=(a037-a049);
  a037=(a134*a037);
  a037=(a037+a040);
  a037=casadi_fmax(a000,a037);
  a037=casadi_fmin(a087,a037);
  res[3][4]=a037;
  a068=(a068*a045);
  a045=arg[10][2];
  a068=(a068*a045);
  a078=(a078*a068);
  a078=(a117*a078);
  a067=(a067*a068);
  a067=(a111*a067);
  a078=(a078+a067);
  a020=(a020*a068);
  a020=(a056*a020);
  a078=(a078+a020);
  a020=arg[12][17];
  a020=(a086*a020);
  a078=(a078*a020);
  a020=(a087<=a057);
  a068=casadi_fmax(a001,a078);
  a020=(a020?a068:0);
  a068=(a057<=a000);
  a067=casadi_fmin(a001,a078);
  a068=(a068?a067:0);
  a020=(a020+a068);
  a078=(a078-a020);
  a078=(a134*a078);
  a078=(a078+a057);
  a000=casadi_fmax(a000,a078);
  a087=casadi_fmin(a087,a000);
  res[3][5]=a087;
  a087=PMPM_R(30.);
  a000=-PMPM_R(30.);
  a078=arg[12][18];
  a078=(a086*a078);
  a078=(a117*a078);
  a057=(a087<=a081);
  a020=casadi_fmax(a001,a078);
  a057=(a057?a020:0);
  a020=(a081<=a000);
  a068=casadi_fmin(a001,a078);
  a020=(a020?a068:0);
  a057=(a057+a020);
  a078=(a078-a057);
  a078=(a134*a078);
  a078=(a078+a081);
  a078=casadi_fmax(a000,a078);
  a078=casadi_fmin(a087,a078);
  res[3][6]=a078;
  a078=arg[12][19];
  a078=(a086*a078);
  a078=(a111*a078);
  a081=(a087<=a069);
  a057=casadi_fmax(a001,a078);
  a081=(a081?a057:0);
  a057=(a069<=a000);
  a020=casadi_fmin(a001,a078);
  a057=(a057?a020:0);
  a081=(a081+a057);
  a078=(a078-a081);
  a078=(a134*a078);
  a078=(a078+a069);
  a000=casadi_fmax(a000,a078);
  a087=casadi_fmin(a087,a000);
  res[3][7]=a087;
  a087=PMPM_R(300.);
  a000=-PMPM_R(300.);
  a078=arg[12][20];
  a086=(a086*a078);
  a086=(a056*a086);
  a078=(a087<=a024);
  a069=casadi_fmax(a001,a086);
  a078=(a078?a069:0);
  a069=(a024<=a000);
  a081=casadi_fmin(a001,a086);
  a069=(a069?a081:0);
  a078=(a078+a069);
  a086=(a086-a078);
  a134=(a134*a086);
  a134=(a134+a024);
  a000=casadi_fmax(a000,a134);
  a087=casadi_fmin(a087,a000);
  res[3][8]=a087;
  res[4][0]=a051;
  res[4][1]=a090;
  res[4][2]=a062;
  a116=(a116-a105);
  a116=(a116*a072);
  res[5][0]=a116;
  a114=(a114-a038);
  a114=(a114*a055);
  res[5][1]=a114;
  a019=(a019-a043);
  a019=(a019*a065);
  res[5][2]=a019;
  res[6][0]=a007;
  res[6][1]=a005;
  res[7][0]=a091;
  res[7][1]=a097;
  res[8][0]=a117;
  res[8][1]=a111;
  res[8][2]=a056;
  res[9][0]=a108;
  res[9][1]=a012;
  a012=PMPM_R(150.);
  res[9][2]=a012;
  res[10][0]=a010;
  res[10][1]=a119;
  res[10][2]=a047;
  res[11][0]=a100;
  res[11][1]=a002;
  res[11][2]=a001;
  a099=(-a099);
  res[12][0]=a099;
  a004=(-a004);
  res[12][1]=a004;
  res[13][0]=a112;
  res[13][1]=a104;
  res[13][2]=a046;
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
  casadi_real pmpm_sc21; PMPM_SINCOS(a07, pmpm_sc21, a08);
  a09=arg[0][0];
  casadi_real pmpm_sc22; PMPM_SINCOS(a09, a10, pmpm_sc22);
  a11=(a08*a10);
  a12=(a06*a11);
  a13=-PMPM_R(8.6602540378443865e-02);
  a14=pmpm_sc21;
  a15=(a13*a14);
  a12=(a12-a15);
  a15=(a05*a12);
  a16=-PMPM_R(3.3000000000000002e-01);
  a17=arg[0][2];
  casadi_real pmpm_sc23; PMPM_SINCOS(a17, pmpm_sc23, a18);
  a19=pmpm_sc22;
  a20=(a18*a19);
  a10=(a10*a14);
  a17=pmpm_sc23;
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
  casadi_real a156, a157, a158, a159, a160;
  a000=arg[0][3];
  res[0][0]=a000;
  a001=arg[0][4];
  res[0][1]=a001;
  a002=arg[0][5];
  res[0][2]=a002;
  a003=PMPM_R(3.3000000000000002e-01);
  a004=PMPM_R(1.0000000000000001e-01);
  a005=arg[0][2];
  casadi_real pmpm_sc24; PMPM_SINCOS(a005, pmpm_sc24, a006);
  a007=arg[0][1];
  casadi_real pmpm_sc25; PMPM_SINCOS(a007, a008, pmpm_sc25);
  a009=(a006*a008);
  a010=arg[0][0];
  casadi_real pmpm_sc26; PMPM_SINCOS(a010, a011, pmpm_sc26);
  a012=(a009*a011);
  a010=pmpm_sc26;
  a005=pmpm_sc24;
  a013=(a010*a005);
  a012=(a012-a013);
  a013=(a004*a012);
  a014=PMPM_R(6.1232339957367663e-18);
  a007=pmpm_sc25;
  a015=(a007*a006);
  a016=(a014*a015);
  a013=(a013+a016);
  a016=(a003*a013);
  a017=(a007*a011);
  a018=(a004*a017);
  a019=(a014*a008);
  a018=(a018-a019);
  a019=(a014*a018);
  a019=(a016+a019);
  a020=(a018+a003);
  a021=casadi_sq(a020);
  a022=(a006*a010);
  a023=(a005*a008);
  a024=(a023*a011);
  a022=(a022+a024);
  a024=(a004*a022);
  a025=(a007*a005);
  a026=(a014*a025);
  a024=(a024+a026);
  a026=-PMPM_R(1.0000000000000001e-01);
  a027=(a024+a026);
  a028=casadi_sq(a027);
  a021=(a021+a028);
  a028=-PMPM_R(6.1232339957367663e-18);
  a029=(a013+a028);
  a030=casadi_sq(a029);
  a021=(a021+a030);
  a030=pmpm_sqrt(a021);
  a031=(a019/a030);
  a032=(a031*a006);
  a033=(a026*a018);
  a034=-PMPM_R(3.3000000000000002e-01);
  a035=(a034*a024);
  a033=(a033+a035);
  a035=(a033/a030);
  a036=(a035*a005);
  a032=(a032-a036);
  a036=casadi_sq(a032);
  a037=arg[3][17];
  a038=(a004*a037);
  a036=(a036*a038);
  a039=PMPM_R(2.9999999999999999e-02);
  a040=arg[3][0];
  a039=(a039*a040);
  a041=casadi_sq(a010);
  a041=(a039*a041);
  a036=(a036+a041);
  a041=-PMPM_R(5.0000000000000017e-02);
  a042=(a041*a012);
  a043=-PMPM_R(8.6602540378443865e-02);
  a044=(a043*a015);
  a042=(a042+a044);
  a044=(a003*a042);
  a045=(a041*a017);
  a046=(a043*a008);
  a045=(a045-a046);
  a046=(a043*a045);
  a046=(a044+a046);
  a047=(a041*a022);
  a048=(a043*a025);
  a047=(a047+a048);
  a048=PMPM_R(5.0000000000000017e-02);
  a049=(a047+a048);
  a050=casadi_sq(a049);
  a051=PMPM_R(8.6602540378443865e-02);
  a052=(a042+a051);
  a053=casadi_sq(a052);
  a050=(a050+a053);
  a053=(a045+a003);
  a054=casadi_sq(a053);
  a050=(a050+a054);
  a054=pmpm_sqrt(a050);
  a055=(a046/a054);
  a056=(a055*a006);
  a057=(a048*a045);
  a058=(a034*a047);
  a057=(a057+a058);
  a058=(a057/a054);
  a059=(a058*a005);
  a056=(a056-a059);
  a059=casadi_sq(a056);
  a059=(a059*a038);
  a036=(a036+a059);
  a059=-PMPM_R(5.0000000000000044e-02);
  a012=(a059*a012);
  a060=PMPM_R(8.6602540378443837e-02);
  a061=(a060*a015);
  a012=(a012+a061);
  a061=(a003*a012);
  a062=(a059*a017);
  a063=(a060*a008);
  a062=(a062-a063);
  a063=(a060*a062);
  a063=(a061+a063);
  a022=(a059*a022);
  a064=(a060*a025);
  a022=(a022+a064);
  a064=PMPM_R(5.0000000000000044e-02);
  a065=(a022+a064);
  a066=casadi_sq(a065);
  a067=(a062+a003);
  a068=casadi_sq(a067);
  a066=(a066+a068);
  a068=-PMPM_R(8.6602540378443837e-02);
  a069=(a012+a068);
  a070=casadi_sq(a069);
  a066=(a066+a070);
  a070=pmpm_sqrt(a066);
  a071=(a063/a070);
  a072=(a071*a006);
  a073=(a064*a062);
  a034=(a034*a022);
  a073=(a073+a034);
  a034=(a073/a070);
  a074=(a034*a005);
  a072=(a072-a074);
  a074=casadi_sq(a072);
  a074=(a074*a038);
  a036=(a036+a074);
  a074=PMPM_R(2.0000000000000000e-02);
  a074=(a074*a040);
  a075=casadi_sq(a011);
  a075=(a074*a075);
  a036=(a036+a075);
  a075=(a004*a013);
  a028=(a028*a024);
  a075=(a075+a028);
  a028=(a075/a030);
  a076=casadi_sq(a028);
  a076=(a076*a038);
  a077=casadi_sq(a017);
  a077=(a039*a077);
  a078=casadi_sq(a008);
  a078=(a039*a078);
  a077=(a077+a078);
  a076=(a076+a077);
  a077=(a051*a047);
  a041=(a041*a042);
  a077=(a077+a041);
  a041=(a077/a054);
  a078=casadi_sq(a041);
  a078=(a078*a038);
  a076=(a076+a078);
  a068=(a068*a022);
  a059=(a059*a012);
  a068=(a068+a059);
  a059=(a068/a070);
  a078=casadi_sq(a059);
  a078=(a078*a038);
  a076=(a076+a078);
  a078=(a007*a010);
  a079=casadi_sq(a078);
  a079=(a074*a079);
  a076=(a076+a079);
  a079=(a036*a076);
  a080=(a032*a038);
  a081=(a080*a028);
  a082=(a039*a010);
  a083=(a017*a082);
  a084=(a074*a011);
  a085=(a078*a084);
  a083=(a083-a085);
  a081=(a081+a083);
  a083=(a056*a038);
  a085=(a083*a041);
  a081=(a081+a085);
  a085=(a072*a038);
  a086=(a085*a059);
  a081=(a081+a086);
  a086=casadi_sq(a081);
  a079=(a079-a086);
  a086=(a035*a015);
  a087=(a031*a025);
  a086=(a086+a087);
  a087=(a028*a008);
  a086=(a086-a087);
  a087=(a086*a038);
  a088=(a087*a028);
  a089=(a039*a008);
  a088=(a088-a089);
  a089=(a058*a015);
  a090=(a055*a025);
  a089=(a089+a090);
  a090=(a041*a008);
  a089=(a089-a090);
  a090=(a089*a038);
  a091=(a090*a041);
  a088=(a088+a091);
  a091=(a034*a015);
  a092=(a071*a025);
  a091=(a091+a092);
  a092=(a059*a008);
  a091=(a091-a092);
  a092=(a091*a038);
  a093=(a092*a059);
  a088=(a088+a093);
  a093=(a088*a081);
  a094=(a032*a087);
  a095=(a056*a090);
  a094=(a094+a095);
  a095=(a072*a092);
  a094=(a094+a095);
  a095=(a094*a076);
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
  a099=(a003/a030);
  a100=(a013*a008);
  a101=(a018*a015);
  a100=(a100+a101);
  a101=(a099*a100);
  a029=(a029/a030);
  a102=(a018*a025);
  a103=(a024*a008);
  a102=(a102+a103);
  a103=(a029*a102);
  a027=(a027/a030);
  a104=(a027*a100);
  a103=(a103-a104);
  a020=(a020/a030);
  a104=(a024*a015);
  a105=(a013*a025);
  a104=(a104-a105);
  a105=(a020*a104);
  a103=(a103+a105);
  a103=(a103/a021);
  a105=(a103*a033);
  a101=(a101-a105);
  a004=(a004/a030);
  a105=(a004*a104);
  a101=(a101-a105);
  a105=(a101*a015);
  a106=(a099*a102);
  a107=(a103*a019);
  a106=(a106-a107);
  a107=(a014/a030);
  a104=(a107*a104);
  a106=(a106+a104);
  a104=(a106*a025);
  a105=(a105+a104);
  a102=(a004*a102);
  a103=(a103*a075);
  a102=(a102-a103);
  a100=(a107*a100);
  a102=(a102+a100);
  a100=(a102*a008);
  a105=(a105-a100);
  a100=PMPM_R(2.0000000000000001e-01);
  a100=(a100*a037);
  a037=(a086*a100);
  a103=(a105*a037);
  a104=(a048/a054);
  a108=(a047*a015);
  a109=(a042*a025);
  a108=(a108-a109);
  a109=(a104*a108);
  a052=(a052/a054);
  a110=(a045*a025);
  a111=(a047*a008);
  a110=(a110+a111);
  a111=(a052*a110);
  a049=(a049/a054);
  a112=(a042*a008);
  a113=(a045*a015);
  a112=(a112+a113);
  a113=(a049*a112);
  a111=(a111-a113);
  a053=(a053/a054);
  a113=(a053*a108);
  a111=(a111+a113);
  a111=(a111/a050);
  a113=(a111*a057);
  a109=(a109-a113);
  a113=(a003/a054);
  a114=(a113*a112);
  a109=(a109+a114);
  a114=(a109*a015);
  a115=(a113*a110);
  a116=(a111*a046);
  a115=(a115-a116);
  a051=(a051/a054);
  a108=(a051*a108);
  a115=(a115-a108);
  a108=(a115*a025);
  a114=(a114+a108);
  a111=(a111*a077);
  a112=(a051*a112);
  a111=(a111+a112);
  a110=(a104*a110);
  a111=(a111+a110);
  a110=(a111*a008);
  a114=(a114+a110);
  a110=(a089*a100);
  a112=(a114*a110);
  a103=(a103+a112);
  a112=(a064/a070);
  a108=(a022*a015);
  a116=(a012*a025);
  a108=(a108-a116);
  a116=(a112*a108);
  a069=(a069/a070);
  a117=(a062*a025);
  a118=(a022*a008);
  a117=(a117+a118);
  a118=(a069*a117);
  a065=(a065/a070);
  a119=(a012*a008);
  a120=(a062*a015);
  a119=(a119+a120);
  a120=(a065*a119);
  a118=(a118-a120);
  a067=(a067/a070);
  a120=(a067*a108);
  a118=(a118+a120);
  a118=(a118/a066);
  a120=(a118*a073);
  a116=(a116-a120);
  a003=(a003/a070);
  a120=(a003*a119);
  a116=(a116+a120);
  a120=(a116*a015);
  a121=(a003*a117);
  a122=(a118*a063);
  a121=(a121-a122);
  a122=(a060/a070);
  a108=(a122*a108);
  a121=(a121+a108);
  a108=(a121*a025);
  a120=(a120+a108);
  a119=(a122*a119);
  a118=(a118*a068);
  a119=(a119-a118);
  a117=(a112*a117);
  a119=(a119-a117);
  a117=(a119*a008);
  a120=(a120-a117);
  a117=(a091*a100);
  a118=(a120*a117);
  a103=(a103+a118);
  a118=casadi_sq(a000);
  a103=(a103*a118);
  a106=(a106*a006);
  a101=(a101*a005);
  a106=(a106-a101);
  a101=(a032*a100);
  a108=(a106*a101);
  a123=PMPM_R(5.9999999999999998e-02);
  a123=(a123*a040);
  a124=(a123*a010);
  a125=(a124*a011);
  a108=(a108-a125);
  a115=(a115*a006);
  a109=(a109*a005);
  a115=(a115-a109);
  a109=(a056*a100);
  a125=(a115*a109);
  a108=(a108+a125);
  a121=(a121*a006);
  a116=(a116*a005);
  a121=(a121-a116);
  a116=(a072*a100);
  a125=(a121*a116);
  a108=(a108+a125);
  a125=PMPM_R(4.0000000000000001e-02);
  a125=(a125*a040);
  a040=(a125*a011);
  a126=(a040*a010);
  a108=(a108+a126);
  a126=casadi_sq(a001);
  a108=(a108*a126);
  a103=(a103+a108);
  a108=(a028*a100);
  a127=(a102*a108);
  a128=(a017*a123);
  a129=(a128*a078);
  a127=(a127+a129);
  a129=(a041*a100);
  a130=(a111*a129);
  a127=(a127-a130);
  a100=(a059*a100);
  a130=(a119*a100);
  a127=(a127+a130);
  a125=(a078*a125);
  a130=(a125*a017);
  a127=(a127-a130);
  a130=casadi_sq(a002);
  a127=(a127*a130);
  a103=(a103+a127);
  a127=(a106*a087);
  a131=(a115*a090);
  a127=(a127+a131);
  a131=(a121*a092);
  a127=(a127+a131);
  a131=(a105*a080);
  a127=(a127+a131);
  a131=(a114*a083);
  a127=(a127+a131);
  a131=(a120*a085);
  a127=(a127+a131);
  a131=(PMPM_R(2.)*a000);
  a132=(a131*a001);
  a127=(a127*a132);
  a103=(a103+a127);
  a127=(a087*a102);
  a133=(a090*a111);
  a127=(a127-a133);
  a133=(a092*a119);
  a127=(a127+a133);
  a133=(a028*a038);
  a105=(a105*a133);
  a127=(a127+a105);
  a105=(a041*a038);
  a114=(a114*a105);
  a127=(a127+a114);
  a038=(a059*a038);
  a120=(a120*a038);
  a127=(a127+a120);
  a131=(a131*a002);
  a127=(a127*a131);
  a103=(a103+a127);
  a102=(a080*a102);
  a127=(a082*a078);
  a102=(a102+a127);
  a111=(a083*a111);
  a102=(a102-a111);
  a119=(a085*a119);
  a102=(a102+a119);
  a119=(a084*a017);
  a102=(a102+a119);
  a106=(a106*a133);
  a102=(a102+a106);
  a115=(a115*a105);
  a102=(a102+a115);
  a121=(a121*a038);
  a102=(a102+a121);
  a121=(a017*a039);
  a115=(a121*a011);
  a102=(a102-a115);
  a074=(a078*a074);
  a115=(a074*a010);
  a102=(a102-a115);
  a115=(PMPM_R(2.)*a001);
  a115=(a115*a002);
  a102=(a102*a115);
  a103=(a103+a102);
  a103=(a098*a103);
  a102=arg[2][0];
  a103=(a103-a102);
  a102=PMPM_R(8473.);
  a106=PMPM_R(3.3333333333333335e+00);
  a119=PMPM_R(3.5999999999999999e-01);
  a111=(a119-a030);
  a127=(a106*a111);
  a120=casadi_sq(a127);
  a120=(a102*a120);
  a114=-PMPM_R(2.9500000000000000e+01);
  a120=(a120+a114);
  a134=-PMPM_R(10440.);
  a111=(a134*a111);
  a120=(a120+a111);
  a111=arg[3][9];
  a120=(a120*a111);
  a135=arg[3][19];
  a136=arg[0][15];
  a137=(a135*a136);
  a120=(a120-a137);
  a137=(a086*a000);
  a138=(a028*a002);
  a137=(a137+a138);
  a138=(a032*a001);
  a137=(a137+a138);
  a138=arg[3][6];
  a139=(a137/a138);
  a139=pmpm_tanh(a139);
  a140=arg[3][5];
  a139=(a139*a140);
  a120=(a120-a139);
  a139=arg[3][7];
  a141=(a137*a139);
  a120=(a120-a141);
  a141=PMPM_R(4.2700000000000004e-03);
  a142=PMPM_R(1.);
  a127=(a142-a127);
  a143=casadi_sq(a127);
  a144=(a141*a143);
  a145=-PMPM_R(1.6999999999999999e-03);
  a144=(a144+a145);
  a146=arg[3][8];
  a144=(a144*a146);
  a147=arg[0][6];
  a144=(a144*a147);
  a120=(a120+a144);
  a086=(a120*a086);
  a103=(a103+a086);
  a086=(a119-a054);
  a144=(a106*a086);
  a148=casadi_sq(a144);
  a148=(a102*a148);
  a148=(a148+a114);
  a086=(a134*a086);
  a148=(a148+a086);
  a148=(a148*a111);
  a086=arg[0][16];
  a149=(a135*a086);
  a148=(a148-a149);
  a149=(a089*a000);
  a150=(a041*a002);
  a149=(a149+a150);
  a150=(a056*a001);
  a149=(a149+a150);
  a150=(a149/a138);
  a150=pmpm_tanh(a150);
  a150=(a150*a140);
  a148=(a148-a150);
  a150=(a149*a139);
  a148=(a148-a150);
  a144=(a142-a144);
  a150=casadi_sq(a144);
  a151=(a141*a150);
  a151=(a151+a145);
  a151=(a151*a146);
  a152=arg[0][7];
  a151=(a151*a152);
  a148=(a148+a151);
  a089=(a148*a089);
  a103=(a103+a089);
  a119=(a119-a070);
  a106=(a106*a119);
  a089=casadi_sq(a106);
  a102=(a102*a089);
  a102=(a102+a114);
  a134=(a134*a119);
  a102=(a102+a134);
  a102=(a102*a111);
  a111=arg[0][17];
  a135=(a135*a111);
  a102=(a102-a135);
  a135=(a091*a000);
  a134=(a059*a002);
  a135=(a135+a134);
  a134=(a072*a001);
  a135=(a135+a134);
  a138=(a135/a138);
  a138=pmpm_tanh(a138);
  a138=(a138*a140);
  a102=(a102-a138);
  a139=(a135*a139);
  a102=(a102-a139);
  a106=(a142-a106);
  a139=casadi_sq(a106);
  a141=(a141*a139);
  a141=(a141+a145);
  a141=(a141*a146);
  a146=arg[0][8];
  a141=(a141*a146);
  a102=(a102+a141);
  a091=(a102*a091);
  a103=(a103+a091);
  a091=(a015*a000);
  a141=(a005*a001);
  a091=(a091-a141);
  a141=arg[3][1];
  a141=(a091*a141);
  a145=(a141*a015);
  a103=(a103-a145);
  a145=(a025*a000);
  a138=(a006*a001);
  a145=(a145+a138);
  a138=arg[3][2];
  a138=(a145*a138);
  a140=(a138*a025);
  a103=(a103-a140);
  a140=(a008*a000);
  a140=(a002-a140);
  a134=arg[3][3];
  a134=(a140*a134);
  a119=(a134*a008);
  a103=(a103+a119);
  a119=(a024*a091);
  a114=(a013*a145);
  a119=(a119-a114);
  a114=(a119/a030);
  a014=(a014*a114);
  a089=(a018*a145);
  a151=(a024*a140);
  a089=(a089-a151);
  a151=(a089*a099);
  a014=(a014+a151);
  a151=(a089*a029);
  a153=(a013*a140);
  a154=(a018*a091);
  a153=(a153-a154);
  a154=(a153*a027);
  a151=(a151+a154);
  a119=(a119*a020);
  a151=(a151+a119);
  a151=(a151/a021);
  a119=(a151*a019);
  a014=(a014-a119);
  a119=(a014*a025);
  a026=(a026*a114);
  a114=(a151*a033);
  a026=(a026-a114);
  a114=(a153*a099);
  a026=(a026-a114);
  a114=(a026*a015);
  a119=(a119+a114);
  a089=(a089*a004);
  a151=(a151*a075);
  a089=(a089-a151);
  a153=(a153*a107);
  a089=(a089-a153);
  a153=(a089*a008);
  a119=(a119-a153);
  a153=(a009*a001);
  a151=(a025*a002);
  a153=(a153+a151);
  a151=(a035*a153);
  a119=(a119-a151);
  a151=(a015*a002);
  a114=(a023*a001);
  a151=(a151-a114);
  a114=(a031*a151);
  a119=(a119+a114);
  a114=(a007*a001);
  a154=(a028*a114);
  a119=(a119-a154);
  a154=(a119*a037);
  a155=(a047*a091);
  a156=(a042*a145);
  a155=(a155-a156);
  a156=(a155/a054);
  a043=(a043*a156);
  a157=(a045*a145);
  a158=(a047*a140);
  a157=(a157-a158);
  a158=(a157*a113);
  a043=(a043+a158);
  a158=(a157*a052);
  a159=(a042*a140);
  a160=(a045*a091);
  a159=(a159-a160);
  a160=(a159*a049);
  a158=(a158+a160);
  a155=(a155*a053);
  a158=(a158+a155);
  a158=(a158/a050);
  a155=(a158*a046);
  a043=(a043-a155);
  a155=(a043*a025);
  a048=(a048*a156);
  a156=(a158*a057);
  a048=(a048-a156);
  a156=(a159*a113);
  a048=(a048-a156);
  a156=(a048*a015);
  a155=(a155+a156);
  a159=(a159*a051);
  a158=(a158*a077);
  a159=(a159-a158);
  a157=(a157*a104);
  a159=(a159-a157);
  a157=(a159*a008);
  a155=(a155-a157);
  a157=(a058*a153);
  a155=(a155-a157);
  a157=(a055*a151);
  a155=(a155+a157);
  a157=(a041*a114);
  a155=(a155-a157);
  a157=(a155*a110);
  a154=(a154+a157);
  a157=(a022*a091);
  a158=(a012*a145);
  a157=(a157-a158);
  a158=(a157/a070);
  a060=(a060*a158);
  a145=(a062*a145);
  a156=(a022*a140);
  a145=(a145-a156);
  a156=(a145*a003);
  a060=(a060+a156);
  a156=(a145*a069);
  a140=(a012*a140);
  a091=(a062*a091);
  a140=(a140-a091);
  a091=(a140*a065);
  a156=(a156+a091);
  a157=(a157*a067);
  a156=(a156+a157);
  a156=(a156/a066);
  a157=(a156*a063);
  a060=(a060-a157);
  a157=(a060*a025);
  a064=(a064*a158);
  a158=(a156*a073);
  a064=(a064-a158);
  a158=(a140*a003);
  a064=(a064-a158);
  a158=(a064*a015);
  a157=(a157+a158);
  a156=(a156*a068);
  a145=(a145*a112);
  a156=(a156+a145);
  a140=(a140*a122);
  a156=(a156+a140);
  a140=(a156*a008);
  a157=(a157+a140);
  a153=(a034*a153);
  a157=(a157-a153);
  a151=(a071*a151);
  a157=(a157+a151);
  a151=(a059*a114);
  a157=(a157-a151);
  a151=(a157*a117);
  a154=(a154+a151);
  a154=(a154*a000);
  a103=(a103-a154);
  a154=(a119*a080);
  a014=(a014*a006);
  a026=(a026*a005);
  a014=(a014-a026);
  a026=(a006*a002);
  a151=(a035*a026);
  a014=(a014-a151);
  a151=(a005*a002);
  a153=(a031*a151);
  a014=(a014-a153);
  a153=(a014*a087);
  a154=(a154+a153);
  a153=(a155*a083);
  a154=(a154+a153);
  a043=(a043*a006);
  a048=(a048*a005);
  a043=(a043-a048);
  a048=(a058*a026);
  a043=(a043-a048);
  a048=(a055*a151);
  a043=(a043-a048);
  a048=(a043*a090);
  a154=(a154+a048);
  a048=(a157*a085);
  a154=(a154+a048);
  a060=(a060*a006);
  a064=(a064*a005);
  a060=(a060-a064);
  a026=(a034*a026);
  a060=(a060-a026);
  a151=(a071*a151);
  a060=(a060-a151);
  a151=(a060*a092);
  a154=(a154+a151);
  a151=(a154*a001);
  a103=(a103-a151);
  a151=(a089*a087);
  a026=(a114*a039);
  a151=(a151-a026);
  a026=(a159*a090);
  a151=(a151+a026);
  a026=(a156*a092);
  a151=(a151-a026);
  a119=(a119*a133);
  a151=(a151+a119);
  a155=(a155*a105);
  a151=(a151+a155);
  a157=(a157*a038);
  a151=(a151+a157);
  a157=(a151*a002);
  a103=(a103-a157);
  a157=arg[3][4];
  a155=(a017*a157);
  a103=(a103+a155);
  a079=(a079*a103);
  a093=(a093/a095);
  a155=(a024*a005);
  a119=(a013*a006);
  a155=(a155+a119);
  a119=(a004*a155);
  a026=(a018*a006);
  a064=(a029*a026);
  a018=(a018*a005);
  a048=(a027*a018);
  a064=(a064+a048);
  a020=(a020*a155);
  a064=(a064-a020);
  a064=(a064/a021);
  a020=(a064*a033);
  a048=(a099*a018);
  a020=(a020+a048);
  a119=(a119-a020);
  a020=(a119*a015);
  a048=(a099*a026);
  a153=(a064*a019);
  a048=(a048-a153);
  a155=(a107*a155);
  a048=(a048-a155);
  a155=(a048*a025);
  a020=(a020+a155);
  a026=(a004*a026);
  a064=(a064*a075);
  a026=(a026-a064);
  a018=(a107*a018);
  a026=(a026-a018);
  a018=(a026*a008);
  a020=(a020-a018);
  a018=(a035*a009);
  a020=(a020-a018);
  a018=(a031*a023);
  a020=(a020-a018);
  a018=(a028*a007);
  a020=(a020-a018);
  a018=(a020*a037);
  a064=(a045*a006);
  a155=(a113*a064);
  a153=(a052*a064);
  a045=(a045*a005);
  a140=(a049*a045);
  a153=(a153+a140);
  a140=(a047*a005);
  a145=(a042*a006);
  a140=(a140+a145);
  a053=(a053*a140);
  a153=(a153-a053);
  a153=(a153/a050);
  a053=(a153*a046);
  a155=(a155-a053);
  a053=(a051*a140);
  a155=(a155+a053);
  a053=(a155*a025);
  a145=(a153*a057);
  a140=(a104*a140);
  a145=(a145+a140);
  a140=(a113*a045);
  a145=(a145+a140);
  a140=(a145*a015);
  a053=(a053-a140);
  a045=(a051*a045);
  a153=(a153*a077);
  a045=(a045-a153);
  a064=(a104*a064);
  a045=(a045-a064);
  a064=(a045*a008);
  a053=(a053-a064);
  a064=(a058*a009);
  a053=(a053-a064);
  a064=(a055*a023);
  a053=(a053-a064);
  a064=(a041*a007);
  a053=(a053-a064);
  a064=(a053*a110);
  a018=(a018+a064);
  a064=(a062*a006);
  a153=(a003*a064);
  a140=(a069*a064);
  a062=(a062*a005);
  a158=(a065*a062);
  a140=(a140+a158);
  a158=(a022*a005);
  a091=(a012*a006);
  a158=(a158+a091);
  a067=(a067*a158);
  a140=(a140-a067);
  a140=(a140/a066);
  a067=(a140*a063);
  a153=(a153-a067);
  a067=(a122*a158);
  a153=(a153-a067);
  a067=(a153*a025);
  a091=(a140*a073);
  a158=(a112*a158);
  a091=(a091+a158);
  a158=(a003*a062);
  a091=(a091+a158);
  a158=(a091*a015);
  a067=(a067-a158);
  a140=(a140*a068);
  a062=(a122*a062);
  a140=(a140+a062);
  a064=(a112*a064);
  a140=(a140+a064);
  a064=(a140*a008);
  a067=(a067+a064);
  a009=(a034*a009);
  a067=(a067-a009);
  a023=(a071*a023);
  a067=(a067-a023);
  a023=(a059*a007);
  a067=(a067-a023);
  a023=(a067*a117);
  a018=(a018+a023);
  a018=(a018*a118);
  a048=(a048*a006);
  a119=(a119*a005);
  a048=(a048-a119);
  a119=(a048*a101);
  a145=(a145*a005);
  a155=(a155*a006);
  a145=(a145+a155);
  a155=(a145*a109);
  a119=(a119+a155);
  a091=(a091*a005);
  a153=(a153*a006);
  a091=(a091+a153);
  a153=(a091*a116);
  a119=(a119+a153);
  a119=(a119*a126);
  a018=(a018+a119);
  a119=(a026*a108);
  a153=(a011*a008);
  a155=(a128*a153);
  a119=(a119-a155);
  a155=(a045*a129);
  a119=(a119+a155);
  a155=(a140*a100);
  a119=(a119-a155);
  a155=(a010*a008);
  a023=(a125*a155);
  a119=(a119-a023);
  a123=(a123*a008);
  a023=(a123*a007);
  a119=(a119+a023);
  a119=(a119*a130);
  a018=(a018+a119);
  a119=(a048*a087);
  a023=(a145*a090);
  a119=(a119+a023);
  a023=(a091*a092);
  a119=(a119+a023);
  a023=(a020*a080);
  a119=(a119+a023);
  a023=(a053*a083);
  a119=(a119+a023);
  a023=(a067*a085);
  a119=(a119+a023);
  a119=(a119*a132);
  a018=(a018+a119);
  a119=(a087*a026);
  a039=(a039*a007);
  a119=(a119-a039);
  a039=(a090*a045);
  a119=(a119+a039);
  a039=(a092*a140);
  a119=(a119-a039);
  a020=(a020*a133);
  a119=(a119+a020);
  a053=(a053*a105);
  a119=(a119+a053);
  a067=(a067*a038);
  a119=(a119+a067);
  a119=(a119*a131);
  a018=(a018+a119);
  a026=(a080*a026);
  a119=(a082*a153);
  a026=(a026-a119);
  a045=(a083*a045);
  a026=(a026+a045);
  a140=(a085*a140);
  a026=(a026-a140);
  a140=(a084*a155);
  a026=(a026+a140);
  a048=(a048*a133);
  a026=(a026+a048);
  a145=(a145*a105);
  a026=(a026+a145);
  a091=(a091*a038);
  a026=(a026+a091);
  a026=(a026*a115);
  a018=(a018+a026);
  a018=(a098*a018);
  a026=arg[2][1];
  a018=(a018-a026);
  a032=(a120*a032);
  a018=(a018+a032);
  a056=(a148*a056);
  a018=(a018+a056);
  a072=(a102*a072);
  a018=(a018+a072);
  a141=(a141*a005);
  a018=(a018+a141);
  a138=(a138*a006);
  a018=(a018-a138);
  a154=(a154*a000);
  a018=(a018-a154);
  a154=(a014*a101);
  a010=(a010*a000);
  a040=(a010*a040);
  a011=(a011*a000);
  a124=(a011*a124);
  a040=(a040-a124);
  a154=(a154+a040);
  a040=(a043*a109);
  a154=(a154+a040);
  a040=(a060*a116);
  a154=(a154+a040);
  a154=(a154*a001);
  a018=(a018-a154);
  a154=(a089*a080);
  a078=(a078*a000);
  a153=(a153*a001);
  a078=(a078-a153);
  a082=(a078*a082);
  a121=(a121*a011);
  a082=(a082-a121);
  a074=(a074*a010);
  a082=(a082-a074);
  a017=(a017*a000);
  a074=(a155*a001);
  a017=(a017+a074);
  a084=(a017*a084);
  a082=(a082+a084);
  a154=(a154+a082);
  a082=(a159*a083);
  a154=(a154+a082);
  a082=(a156*a085);
  a154=(a154-a082);
  a014=(a014*a133);
  a154=(a154+a014);
  a043=(a043*a105);
  a154=(a154+a043);
  a060=(a060*a038);
  a154=(a154+a060);
  a060=(a154*a002);
  a018=(a018-a060);
  a155=(a155*a157);
  a018=(a018+a155);
  a155=(a093*a018);
  a079=(a079+a155);
  a097=(a097/a095);
  a027=(a027*a013);
  a029=(a029*a024);
  a027=(a027-a029);
  a027=(a027/a021);
  a075=(a027*a075);
  a004=(a004*a024);
  a075=(a075+a004);
  a107=(a107*a013);
  a075=(a075+a107);
  a107=(a075*a008);
  a033=(a027*a033);
  a016=(a016/a030);
  a033=(a033+a016);
  a016=(a033*a015);
  a027=(a027*a019);
  a099=(a099*a024);
  a027=(a027+a099);
  a099=(a027*a025);
  a016=(a016+a099);
  a107=(a107-a016);
  a016=(a035*a025);
  a107=(a107-a016);
  a016=(a031*a015);
  a107=(a107+a016);
  a037=(a037*a107);
  a016=(a055*a015);
  a049=(a049*a042);
  a052=(a052*a047);
  a049=(a049-a052);
  a049=(a049/a050);
  a057=(a049*a057);
  a044=(a044/a054);
  a057=(a057+a044);
  a044=(a057*a015);
  a046=(a049*a046);
  a113=(a113*a047);
  a046=(a046+a113);
  a113=(a046*a025);
  a044=(a044+a113);
  a051=(a051*a042);
  a049=(a049*a077);
  a051=(a051-a049);
  a104=(a104*a047);
  a051=(a051+a104);
  a104=(a051*a008);
  a044=(a044+a104);
  a104=(a058*a025);
  a044=(a044+a104);
  a016=(a016-a044);
  a110=(a110*a016);
  a037=(a037+a110);
  a110=(a071*a015);
  a065=(a065*a012);
  a069=(a069*a022);
  a065=(a065-a069);
  a065=(a065/a066);
  a073=(a065*a073);
  a061=(a061/a070);
  a073=(a073+a061);
  a015=(a073*a015);
  a063=(a065*a063);
  a003=(a003*a022);
  a063=(a063+a003);
  a003=(a063*a025);
  a015=(a015+a003);
  a112=(a112*a022);
  a065=(a065*a068);
  a122=(a122*a012);
  a065=(a065+a122);
  a112=(a112-a065);
  a008=(a112*a008);
  a015=(a015+a008);
  a025=(a034*a025);
  a015=(a015+a025);
  a110=(a110-a015);
  a117=(a117*a110);
  a037=(a037+a117);
  a037=(a037*a118);
  a033=(a033*a005);
  a027=(a027*a006);
  a033=(a033-a027);
  a035=(a035*a006);
  a033=(a033-a035);
  a031=(a031*a005);
  a033=(a033-a031);
  a101=(a101*a033);
  a057=(a057*a005);
  a046=(a046*a006);
  a057=(a057-a046);
  a058=(a058*a006);
  a057=(a057-a058);
  a055=(a055*a005);
  a057=(a057-a055);
  a109=(a109*a057);
  a101=(a101+a109);
  a073=(a073*a005);
  a063=(a063*a006);
  a073=(a073-a063);
  a034=(a034*a006);
  a073=(a073-a034);
  a071=(a071*a005);
  a073=(a073-a071);
  a116=(a116*a073);
  a101=(a101+a116);
  a101=(a101*a126);
  a037=(a037+a101);
  a101=(a129*a051);
  a126=(a108*a075);
  a101=(a101-a126);
  a126=(a100*a112);
  a101=(a101+a126);
  a101=(a101*a130);
  a037=(a037+a101);
  a101=(a087*a033);
  a130=(a090*a057);
  a101=(a101+a130);
  a130=(a092*a073);
  a101=(a101+a130);
  a130=(a080*a107);
  a101=(a101+a130);
  a130=(a083*a016);
  a101=(a101+a130);
  a130=(a085*a110);
  a101=(a101+a130);
  a101=(a101*a132);
  a037=(a037+a101);
  a090=(a090*a051);
  a087=(a087*a075);
  a090=(a090-a087);
  a092=(a092*a112);
  a090=(a090+a092);
  a107=(a107*a133);
  a090=(a090+a107);
  a016=(a016*a105);
  a090=(a090+a016);
  a110=(a110*a038);
  a090=(a090+a110);
  a090=(a090*a131);
  a037=(a037+a090);
  a083=(a083*a051);
  a080=(a080*a075);
  a083=(a083-a080);
  a085=(a085*a112);
  a083=(a083+a085);
  a033=(a033*a133);
  a083=(a083+a033);
  a057=(a057*a105);
  a083=(a083+a057);
  a073=(a073*a038);
  a083=(a083+a073);
  a083=(a083*a115);
  a037=(a037+a083);
  a098=(a098*a037);
  a098=(a098-a134);
  a134=arg[2][2];
  a098=(a098-a134);
  a120=(a120*a028);
  a098=(a098+a120);
  a148=(a148*a041);
  a098=(a098+a148);
  a102=(a102*a059);
  a098=(a098+a102);
  a151=(a151*a000);
  a098=(a098-a151);
  a154=(a154*a001);
  a098=(a098-a154);
  a089=(a089*a108);
  a078=(a078*a128);
  a114=(a114*a123);
  a078=(a078+a114);
  a017=(a017*a125);
  a078=(a078-a017);
  a089=(a089+a078);
  a159=(a159*a129);
  a089=(a089+a159);
  a156=(a156*a100);
  a089=(a089-a156);
  a089=(a089*a002);
  a098=(a098-a089);
  a089=(a097*a098);
  a079=(a079+a089);
  res[0][3]=a079;
  a093=(a093*a103);
  a076=(a096*a076);
  a079=casadi_sq(a088);
  a076=(a076-a079);
  a076=(a076/a095);
  a076=(a076*a018);
  a093=(a093+a076);
  a088=(a094*a088);
  a081=(a096*a081);
  a088=(a088-a081);
  a088=(a088/a095);
  a081=(a088*a098);
  a093=(a093+a081);
  res[0][4]=a093;
  a097=(a097*a103);
  a088=(a088*a018);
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
  a147=(a096+a147);
  a098=PMPM_R(581325.);
  a095=arg[0][18];
  a098=(a098-a095);
  a094=casadi_fmin(a147,a098);
  a036=casadi_fmax(a147,a098);
  a094=(a094/a036);
  a094=casadi_fmax(a097,a094);
  a094=casadi_fmin(a142,a094);
  a088=PMPM_R(7.1428571428571430e-01);
  a018=pmpm_pow(a094,a088);
  a094=(a094/a018);
  a094=(a142-a094);
  a094=pmpm_sqrt(a094);
  a103=PMPM_R(1.5617376188860607e-01);
  a018=(a103*a018);
  a094=(a094*a018);
  a094=(a094*a036);
  a036=(a147<=a098);
  a018=(a036?a142:0);
  a036=(!a036);
  a093=-PMPM_R(1.);
  a036=(a036?a093:0);
  a018=(a018+a036);
  a094=(a094*a018);
  a018=PMPM_R(3.0000000000000001e-06);
  a036=arg[3][14];
  a018=(a018*a036);
  a036=arg[3][16];
  a081=pmpm_sqrt(a036);
  a018=(a018/a081);
  a094=(a094*a018);
  a081=arg[0][9];
  a094=(a094*a081);
  a076=arg[3][10];
  a079=(a094*a076);
  a089=casadi_fmin(a096,a147);
  a002=casadi_fmax(a096,a147);
  a089=(a089/a002);
  a089=casadi_fmax(a097,a089);
  a089=casadi_fmin(a142,a089);
  a156=pmpm_pow(a089,a088);
  a089=(a089/a156);
  a089=(a142-a089);
  a089=pmpm_sqrt(a089);
  a156=(a103*a156);
  a089=(a089*a156);
  a089=(a089*a002);
  a002=(a096<=a147);
  a156=(a002?a142:0);
  a002=(!a002);
  a002=(a002?a093:0);
  a156=(a156+a002);
  a089=(a089*a156);
  a089=(a089*a018);
  a156=arg[0][12];
  a089=(a089*a156);
  a002=arg[3][11];
  a089=(a089*a002);
  a079=(a079-a089);
  a089=PMPM_R(287.);
  a089=(a089*a036);
  a079=(a079*a089);
  a036=PMPM_R(4.9377420114420281e-03);
  a100=(a036*a143);
  a159=-PMPM_R(1.9600732691729883e-03);
  a100=(a100+a159);
  a100=(a137*a100);
  a100=(a100*a147);
  a147=arg[3][12];
  a100=(a100*a147);
  a079=(a079-a100);
  a100=PMPM_R(5.8802198075189646e-04);
  a127=(a100*a127);
  a129=-PMPM_R(8.3972065213075830e-01);
  a143=(a129*a143);
  a143=(a143+a142);
  a127=(a127*a143);
  a143=arg[3][13];
  a127=(a127+a143);
  a079=(a079/a127);
  res[0][6]=a079;
  a152=(a096+a152);
  a079=casadi_fmin(a152,a098);
  a127=casadi_fmax(a152,a098);
  a079=(a079/a127);
  a079=casadi_fmax(a097,a079);
  a079=casadi_fmin(a142,a079);
  a078=pmpm_pow(a079,a088);
  a079=(a079/a078);
  a079=(a142-a079);
  a079=pmpm_sqrt(a079);
  a078=(a103*a078);
  a079=(a079*a078);
  a079=(a079*a127);
  a127=(a152<=a098);
  a078=(a127?a142:0);
  a127=(!a127);
  a127=(a127?a093:0);
  a078=(a078+a127);
  a079=(a079*a078);
  a079=(a079*a018);
  a078=arg[0][10];
  a079=(a079*a078);
  a127=(a079*a076);
  a017=casadi_fmin(a096,a152);
  a125=casadi_fmax(a096,a152);
  a017=(a017/a125);
  a017=casadi_fmax(a097,a017);
  a017=casadi_fmin(a142,a017);
  a114=pmpm_pow(a017,a088);
  a017=(a017/a114);
  a017=(a142-a017);
  a017=pmpm_sqrt(a017);
  a114=(a103*a114);
  a017=(a017*a114);
  a017=(a017*a125);
  a125=(a096<=a152);
  a114=(a125?a142:0);
  a125=(!a125);
  a125=(a125?a093:0);
  a114=(a114+a125);
  a017=(a017*a114);
  a017=(a017*a018);
  a114=arg[0][13];
  a017=(a017*a114);
  a017=(a017*a002);
  a127=(a127-a017);
  a127=(a127*a089);
  a017=(a036*a150);
  a017=(a017+a159);
  a017=(a149*a017);
  a017=(a017*a152);
  a017=(a017*a147);
  a127=(a127-a017);
  a144=(a100*a144);
  a150=(a129*a150);
  a150=(a150+a142);
  a144=(a144*a150);
  a144=(a144+a143);
  a127=(a127/a144);
  res[0][7]=a127;
  a146=(a096+a146);
  a127=casadi_fmin(a146,a098);
  a144=casadi_fmax(a146,a098);
  a127=(a127/a144);
  a127=casadi_fmax(a097,a127);
  a127=casadi_fmin(a142,a127);
  a150=pmpm_pow(a127,a088);
  a127=(a127/a150);
  a127=(a142-a127);
  a127=pmpm_sqrt(a127);
  a150=(a103*a150);
  a127=(a127*a150);
  a127=(a127*a144);
  a098=(a146<=a098);
  a144=(a098?a142:0);
  a098=(!a098);
  a098=(a098?a093:0);
  a144=(a144+a098);
  a127=(a127*a144);
  a127=(a127*a018);
  a144=arg[0][11];
  a127=(a127*a144);
  a076=(a127*a076);
  a098=casadi_fmin(a096,a146);
  a150=casadi_fmax(a096,a146);
  a098=(a098/a150);
  a097=casadi_fmax(a097,a098);
  a097=casadi_fmin(a142,a097);
  a088=pmpm_pow(a097,a088);
  a097=(a097/a088);
  a097=(a142-a097);
  a097=pmpm_sqrt(a097);
  a103=(a103*a088);
  a097=(a097*a103);
  a097=(a097*a150);
  a096=(a096<=a146);
  a150=(a096?a142:0);
  a096=(!a096);
  a096=(a096?a093:0);
  a150=(a150+a096);
  a097=(a097*a150);
  a097=(a097*a018);
  a018=arg[0][14];
  a097=(a097*a018);
  a097=(a097*a002);
  a076=(a076-a097);
  a076=(a076*a089);
  a036=(a036*a139);
  a036=(a036+a159);
  a036=(a135*a036);
  a036=(a036*a146);
  a036=(a036*a147);
  a076=(a076-a036);
  a100=(a100*a106);
  a129=(a129*a139);
  a129=(a129+a142);
  a100=(a100*a129);
  a100=(a100+a143);
  a076=(a076/a100);
  res[0][8]=a076;
  a076=arg[1][0];
  a076=(a076-a081);
  a081=arg[3][15];
  a076=(a076/a081);
  res[0][9]=a076;
  a076=arg[1][1];
  a076=(a076-a078);
  a076=(a076/a081);
  res[0][10]=a076;
  a076=arg[1][2];
  a076=(a076-a144);
  a076=(a076/a081);
  res[0][11]=a076;
  a076=arg[1][3];
  a076=(a076-a156);
  a076=(a076/a081);
  res[0][12]=a076;
  a076=arg[1][4];
  a076=(a076-a114);
  a076=(a076/a081);
  res[0][13]=a076;
  a076=arg[1][5];
  a076=(a076-a018);
  a076=(a076/a081);
  res[0][14]=a076;
  a076=casadi_fabs(a137);
  a076=(a076*a136);
  a137=(a137-a076);
  a076=arg[3][20];
  a137=(a137/a076);
  res[0][15]=a137;
  a137=casadi_fabs(a149);
  a137=(a137*a086);
  a149=(a149-a137);
  a149=(a149/a076);
  res[0][16]=a149;
  a149=casadi_fabs(a135);
  a149=(a149*a111);
  a135=(a135-a149);
  a135=(a135/a076);
  res[0][17]=a135;
  a094=(a094+a079);
  a094=(a094+a127);
  a127=arg[3][21];
  a094=(a094*a127);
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


