/* <ctype.h> of the freestanding RV32 test images (ASCII only). */
#ifndef IMUQ_SHIM_CTYPE_H
#define IMUQ_SHIM_CTYPE_H
int isdigit(int c);
int isxdigit(int c);
int isspace(int c);
int isalpha(int c);
int isalnum(int c);
int isupper(int c);
int islower(int c);
int isprint(int c);
int toupper(int c);
int tolower(int c);
#endif
