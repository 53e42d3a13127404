/* The GLSL lexer (GLSL 1.20 §3.1-§3.7; 1.10 likewise): the preprocessor's
 * expanded text in, an array of tokens out. Keywords and reserved words
 * depend on the version (§3.6): 1.20 adds centroid, invariant and the
 * non-square matrix types; both reserve the words of the list in §3.6.
 * sampler2DRect/sampler2DRectShadow are keywords by default, as Mesa treats
 * ARB_texture_rectangle as always on in desktop GLSL. Version 100 is GLSL
 * ES 1.00 (§3.7): 1.10's keywords with invariant, precision and the
 * precision qualifiers, and the 1D, 3D, shadow and rectangle sampler types
 * reserved. */
#ifndef SGL_GLSL_LEXER_H
#define SGL_GLSL_LEXER_H

#include <stdbool.h>

#include "common.h"
#include "glsl/arena.h"
#include "glsl/info_log.h"
#include "glsl/preprocess.h"

typedef enum sgl_glsl_tok {
    T_EOF,
    T_IDENT,
    T_INTCONST,
    T_FLOATCONST,
    T_BOOLCONST,
    T_TYPE,      /* a basic type keyword: float, vec3, mat2x3, sampler2D, void */
    /* keywords */
    T_ATTRIBUTE, T_CONST, T_UNIFORM, T_VARYING, T_CENTROID, T_INVARIANT,
    T_BREAK, T_CONTINUE, T_DO, T_FOR, T_WHILE, T_IF, T_ELSE,
    T_IN, T_OUT, T_INOUT, T_DISCARD, T_RETURN, T_STRUCT,
    T_PRECISION,      /* GLSL ES 1.00 only: "precision" (§4.5.3) */
    T_PRECISION_QUAL, /* GLSL ES 1.00 only: lowp, mediump, highp (§4.5.2) */
    T_RESERVED,  /* a word reserved for future use (§3.6): always an error */
    /* punctuation */
    T_LPAREN, T_RPAREN, T_LBRACKET, T_RBRACKET, T_LBRACE, T_RBRACE, T_DOT, T_COMMA, T_SEMICOLON,
    T_COLON, T_QUESTION, T_ASSIGN,
    T_PLUS, T_MINUS, T_STAR, T_SLASH, T_PERCENT,
    T_INC, T_DEC,
    T_ADD_ASSIGN, T_SUB_ASSIGN, T_MUL_ASSIGN, T_DIV_ASSIGN,
    T_MOD_ASSIGN, T_LEFT_ASSIGN, T_RIGHT_ASSIGN, T_AND_ASSIGN, T_XOR_ASSIGN, T_OR_ASSIGN,
    T_LT, T_GT, T_LE, T_GE, T_EQ, T_NE,
    T_AND, T_OR, T_XOR, T_BANG, T_TILDE,
    T_AMP, T_BAR, T_CARET, T_SHL, T_SHR,
} sgl_glsl_tok;

typedef struct sgl_glsl_token {
    sgl_glsl_tok kind;
    sgl_glsl_loc loc;      /* for messages: source, line after #line, column */
    int out_line;          /* line in the preprocessed text, 1-based */
    const char *text;      /* identifiers, type and reserved words (arena) */
    const struct sgl_glsl_type *type; /* T_TYPE: the type it names */
    union {
        long long i;       /* T_INTCONST (value as written, may exceed 32 bits) */
        double f;          /* T_FLOATCONST */
        bool b;            /* T_BOOLCONST */
    } v;
} sgl_glsl_token;

typedef struct sgl_glsl_lex_result {
    sgl_glsl_token *tokens;  /* ends with T_EOF */
    int count;
} sgl_glsl_lex_result;

/* Lexes text for GLSL version (110 or 120; 100 for GLSL ES 1.00). origin maps text lines to
 * source/line for messages (NULL: line as is, source 0). Errors go to log;
 * returns false when there was one. */
SGL_HIDDEN bool sgl_glsl_lex(sgl_glsl_arena *a, const char *text, int version,
                             const sgl_glsl_line_origin *origin, int line_count,
                             sgl_glsl_lex_result *out, sgl_glsl_log *log);
/* The spelling of a token kind for messages ("';'"). */
SGL_HIDDEN const char *sgl_glsl_tok_spelling(sgl_glsl_tok kind);

#endif
