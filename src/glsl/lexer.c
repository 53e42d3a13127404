/* The GLSL lexer: see lexer.h. */
#include "glsl/lexer.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "glsl/types.h"

typedef struct keyword {
    const char *word;
    sgl_glsl_tok kind;
    int min_version;   /* a keyword from this version on; below, an identifier */
} keyword;

static const keyword keywords[] = {
    {"attribute", T_ATTRIBUTE, 110}, {"const", T_CONST, 110}, {"uniform", T_UNIFORM, 110},
    {"varying", T_VARYING, 110}, {"centroid", T_CENTROID, 120}, {"invariant", T_INVARIANT, 120},
    {"break", T_BREAK, 110}, {"continue", T_CONTINUE, 110}, {"do", T_DO, 110}, {"for", T_FOR, 110},
    {"while", T_WHILE, 110}, {"if", T_IF, 110}, {"else", T_ELSE, 110}, {"in", T_IN, 110},
    {"out", T_OUT, 110}, {"inout", T_INOUT, 110}, {"discard", T_DISCARD, 110},
    {"return", T_RETURN, 110}, {"struct", T_STRUCT, 110},
    {"true", T_BOOLCONST, 110}, {"false", T_BOOLCONST, 110},
    {"float", T_TYPE, 110}, {"int", T_TYPE, 110}, {"void", T_TYPE, 110}, {"bool", T_TYPE, 110},
    {"vec2", T_TYPE, 110}, {"vec3", T_TYPE, 110}, {"vec4", T_TYPE, 110},
    {"ivec2", T_TYPE, 110}, {"ivec3", T_TYPE, 110}, {"ivec4", T_TYPE, 110},
    {"bvec2", T_TYPE, 110}, {"bvec3", T_TYPE, 110}, {"bvec4", T_TYPE, 110},
    {"mat2", T_TYPE, 110}, {"mat3", T_TYPE, 110}, {"mat4", T_TYPE, 110},
    {"mat2x2", T_TYPE, 120}, {"mat2x3", T_TYPE, 120}, {"mat2x4", T_TYPE, 120},
    {"mat3x2", T_TYPE, 120}, {"mat3x3", T_TYPE, 120}, {"mat3x4", T_TYPE, 120},
    {"mat4x2", T_TYPE, 120}, {"mat4x3", T_TYPE, 120}, {"mat4x4", T_TYPE, 120},
    {"sampler1D", T_TYPE, 110}, {"sampler2D", T_TYPE, 110}, {"sampler3D", T_TYPE, 110},
    {"samplerCube", T_TYPE, 110}, {"sampler1DShadow", T_TYPE, 110}, {"sampler2DShadow", T_TYPE, 110},
    /* §3.6 reserves these, but ARB_texture_rectangle is on by default. */
    {"sampler2DRect", T_TYPE, 110}, {"sampler2DRectShadow", T_TYPE, 110},
};

/* GLSL 1.10/1.20 §3.6: "reserved for future use. Using them will result in
 * an error". 1.20 adds the precision words (1.30 made them keywords). */
static const keyword reserved[] = {
    {"asm", T_RESERVED, 110}, {"class", T_RESERVED, 110}, {"union", T_RESERVED, 110},
    {"enum", T_RESERVED, 110}, {"typedef", T_RESERVED, 110}, {"template", T_RESERVED, 110},
    {"this", T_RESERVED, 110}, {"packed", T_RESERVED, 110}, {"goto", T_RESERVED, 110},
    {"switch", T_RESERVED, 110}, {"default", T_RESERVED, 110}, {"inline", T_RESERVED, 110},
    {"noinline", T_RESERVED, 110}, {"volatile", T_RESERVED, 110}, {"public", T_RESERVED, 110},
    {"static", T_RESERVED, 110}, {"extern", T_RESERVED, 110}, {"external", T_RESERVED, 110},
    {"interface", T_RESERVED, 110}, {"long", T_RESERVED, 110}, {"short", T_RESERVED, 110},
    {"double", T_RESERVED, 110}, {"half", T_RESERVED, 110}, {"fixed", T_RESERVED, 110},
    {"unsigned", T_RESERVED, 110}, {"input", T_RESERVED, 110}, {"output", T_RESERVED, 110},
    {"hvec2", T_RESERVED, 110}, {"hvec3", T_RESERVED, 110}, {"hvec4", T_RESERVED, 110},
    {"dvec2", T_RESERVED, 110}, {"dvec3", T_RESERVED, 110}, {"dvec4", T_RESERVED, 110},
    {"fvec2", T_RESERVED, 110}, {"fvec3", T_RESERVED, 110}, {"fvec4", T_RESERVED, 110},
    {"sampler3DRect", T_RESERVED, 110}, {"sizeof", T_RESERVED, 110}, {"cast", T_RESERVED, 110},
    {"namespace", T_RESERVED, 110}, {"using", T_RESERVED, 110},
    {"lowp", T_RESERVED, 120}, {"mediump", T_RESERVED, 120}, {"highp", T_RESERVED, 120},
    {"precision", T_RESERVED, 120},
};

/* GLSL ES 1.00 §3.7: its keywords that 1.10 lacks, and the 1.10 keywords
 * it reserves; otherwise it has 1.10's lists. */
static const keyword es_keywords[] = {
    {"invariant", T_INVARIANT, 100}, {"precision", T_PRECISION, 100},
    {"lowp", T_PRECISION_QUAL, 100}, {"mediump", T_PRECISION_QUAL, 100}, {"highp", T_PRECISION_QUAL, 100},
    {"sampler1D", T_RESERVED, 100}, {"sampler3D", T_RESERVED, 100}, {"sampler1DShadow", T_RESERVED, 100},
    {"sampler2DShadow", T_RESERVED, 100}, {"sampler2DRect", T_RESERVED, 100},
    {"sampler2DRectShadow", T_RESERVED, 100}, {"flat", T_RESERVED, 100}, {"superp", T_RESERVED, 100},
};

static const char *const spellings[] = {
    [T_EOF] = "end of file", [T_IDENT] = "identifier", [T_INTCONST] = "integer constant",
    [T_FLOATCONST] = "floating-point constant", [T_BOOLCONST] = "boolean constant",
    [T_TYPE] = "type name", [T_ATTRIBUTE] = "attribute", [T_CONST] = "const",
    [T_UNIFORM] = "uniform", [T_VARYING] = "varying", [T_CENTROID] = "centroid",
    [T_INVARIANT] = "invariant", [T_BREAK] = "break", [T_CONTINUE] = "continue", [T_DO] = "do",
    [T_FOR] = "for", [T_WHILE] = "while", [T_IF] = "if", [T_ELSE] = "else", [T_IN] = "in",
    [T_OUT] = "out", [T_INOUT] = "inout", [T_DISCARD] = "discard", [T_RETURN] = "return",
    [T_STRUCT] = "struct", [T_PRECISION] = "precision", [T_PRECISION_QUAL] = "precision qualifier",
    [T_RESERVED] = "reserved word", [T_LPAREN] = "(", [T_RPAREN] = ")",
    [T_LBRACKET] = "[", [T_RBRACKET] = "]", [T_LBRACE] = "{", [T_RBRACE] = "}", [T_DOT] = ".",
    [T_COMMA] = ",", [T_SEMICOLON] = ";", [T_COLON] = ":", [T_QUESTION] = "?", [T_ASSIGN] = "=",
    [T_PLUS] = "+", [T_MINUS] = "-", [T_STAR] = "*", [T_SLASH] = "/", [T_PERCENT] = "%",
    [T_INC] = "++", [T_DEC] = "--", [T_ADD_ASSIGN] = "+=", [T_SUB_ASSIGN] = "-=",
    [T_MUL_ASSIGN] = "*=", [T_DIV_ASSIGN] = "/=", [T_MOD_ASSIGN] = "%=", [T_LEFT_ASSIGN] = "<<=",
    [T_RIGHT_ASSIGN] = ">>=", [T_AND_ASSIGN] = "&=", [T_XOR_ASSIGN] = "^=", [T_OR_ASSIGN] = "|=",
    [T_LT] = "<", [T_GT] = ">", [T_LE] = "<=", [T_GE] = ">=", [T_EQ] = "==", [T_NE] = "!=",
    [T_AND] = "&&", [T_OR] = "||", [T_XOR] = "^^", [T_BANG] = "!", [T_TILDE] = "~",
    [T_AMP] = "&", [T_BAR] = "|", [T_CARET] = "^", [T_SHL] = "<<", [T_SHR] = ">>",
};

const char *sgl_glsl_tok_spelling(sgl_glsl_tok kind)
{
    return spellings[kind] ? spellings[kind] : "token";
}

/* Operators, longest first so "<<=" wins over "<<" and "<". */
static const struct {
    const char *s;
    sgl_glsl_tok kind;
} operators[] = {
    {"<<=", T_LEFT_ASSIGN}, {">>=", T_RIGHT_ASSIGN},
    {"++", T_INC}, {"--", T_DEC}, {"+=", T_ADD_ASSIGN}, {"-=", T_SUB_ASSIGN}, {"*=", T_MUL_ASSIGN},
    {"/=", T_DIV_ASSIGN}, {"%=", T_MOD_ASSIGN}, {"&=", T_AND_ASSIGN}, {"^=", T_XOR_ASSIGN},
    {"|=", T_OR_ASSIGN}, {"<=", T_LE}, {">=", T_GE}, {"==", T_EQ}, {"!=", T_NE}, {"&&", T_AND},
    {"||", T_OR}, {"^^", T_XOR}, {"<<", T_SHL}, {">>", T_SHR},
    {"(", T_LPAREN}, {")", T_RPAREN}, {"[", T_LBRACKET}, {"]", T_RBRACKET}, {"{", T_LBRACE},
    {"}", T_RBRACE}, {".", T_DOT}, {",", T_COMMA}, {";", T_SEMICOLON}, {":", T_COLON},
    {"?", T_QUESTION}, {"=", T_ASSIGN}, {"+", T_PLUS}, {"-", T_MINUS}, {"*", T_STAR},
    {"/", T_SLASH}, {"%", T_PERCENT}, {"<", T_LT}, {">", T_GT}, {"!", T_BANG}, {"~", T_TILDE},
    {"&", T_AMP}, {"|", T_BAR}, {"^", T_CARET},
};

typedef struct lexer {
    sgl_glsl_arena *a;
    const char *p, *line_start;
    int line;
    const sgl_glsl_line_origin *origin;
    int line_count;
    sgl_glsl_log *log;
    bool ok;
    sgl_glsl_token *toks;
    int n, cap;
} lexer;

static sgl_glsl_loc loc_at(const lexer *lx, const char *at)
{
    sgl_glsl_loc loc = {0, lx->line, (int)(at - lx->line_start) + 1};
    if (lx->origin && lx->line >= 1 && lx->line <= lx->line_count) {
        loc.source = lx->origin[lx->line - 1].source;
        loc.line = lx->origin[lx->line - 1].line;
    }
    return loc;
}

static sgl_glsl_token *push(lexer *lx, sgl_glsl_tok kind, const char *at)
{
    if (lx->n == lx->cap) {
        int cap = lx->cap ? lx->cap * 2 : 256;
        sgl_glsl_token *t = sgl_glsl_alloc(lx->a, (size_t)cap * sizeof *t);
        if (lx->n)
            memcpy(t, lx->toks, (size_t)lx->n * sizeof *t);
        lx->toks = t;
        lx->cap = cap;
    }
    sgl_glsl_token *t = &lx->toks[lx->n++];
    t->kind = kind;
    t->loc = loc_at(lx, at);
    t->out_line = lx->line;
    return t;
}

static bool is_ident_start(int c)
{
    return isalpha(c) || c == '_';
}

static bool is_ident(int c)
{
    return isalnum(c) || c == '_';
}

/* GLSL 1.20 §4.1.3 integer constants: decimal, octal (leading 0), hex (0x). */
static void lex_number(lexer *lx, int version)
{
    const char *start = lx->p, *q = lx->p;
    bool is_float = false;
    if (q[0] == '0' && (q[1] == 'x' || q[1] == 'X')) {
        q += 2;
        const char *digits = q;
        unsigned long long v = 0;
        bool big = false;
        while (isxdigit((unsigned char)*q)) {
            int d = isdigit((unsigned char)*q) ? *q - '0' : (tolower((unsigned char)*q) - 'a' + 10);
            if (v > (0xffffffffffffull >> 4))
                big = true;
            v = v * 16 + (unsigned long long)d;
            q++;
        }
        sgl_glsl_token *t = push(lx, T_INTCONST, start);
        if (q == digits || is_ident(*q)) {
            sgl_glsl_log_error(lx->log, t->loc, "invalid hexadecimal constant");
            lx->ok = false;
            while (is_ident(*q))
                q++;
        }
        t->v.i = big ? (long long)0x7fffffffffffll : (long long)v;
        lx->p = q;
        return;
    }
    while (isdigit((unsigned char)*q))
        q++;
    if (*q == '.') {
        is_float = true;
        q++;
        while (isdigit((unsigned char)*q))
            q++;
    }
    if (*q == 'e' || *q == 'E') {
        const char *e = q + 1;
        if (*e == '+' || *e == '-')
            e++;
        if (isdigit((unsigned char)*e)) {
            is_float = true;
            q = e;
            while (isdigit((unsigned char)*q))
                q++;
        }
    }
    if (is_float) {
        sgl_glsl_token *t = push(lx, T_FLOATCONST, start);
        t->v.f = strtod(start, NULL);
        /* The 'f' suffix is GLSL 1.30's (§4.1.4); Mesa takes it from
         * 1.20 on, as piglit's glsl-1.20 literal tests expect. */
        if ((*q == 'f' || *q == 'F') && version >= 120)
            q++;
        lx->p = q;
        return;
    }
    sgl_glsl_token *t = push(lx, T_INTCONST, start);
    bool octal = start[0] == '0' && q - start > 1;
    unsigned long long v = 0;
    bool bad = false, big = false;
    for (const char *d = start; d < q; d++) {
        int digit = *d - '0';
        if (octal && digit > 7)
            bad = true;
        if (v > 0xffffffffffffull)
            big = true;
        v = v * (octal ? 8u : 10u) + (unsigned long long)digit;
    }
    if (bad) {
        sgl_glsl_log_error(lx->log, t->loc, "invalid octal constant");
        lx->ok = false;
    }
    t->v.i = big ? (long long)0x7fffffffffffll : (long long)v;
    lx->p = q;
}

/* The kind of a word: a keyword or reserved word of version, else an
 * identifier (the first character first: most words are no keyword). */
static sgl_glsl_tok lookup_word(const char *word, int version)
{
    if (version == 100) {
        for (size_t i = 0; i < sizeof es_keywords / sizeof es_keywords[0]; i++)
            if (word[0] == es_keywords[i].word[0] && !strcmp(word, es_keywords[i].word))
                return es_keywords[i].kind;
        version = 110;
    }
    for (size_t i = 0; i < sizeof keywords / sizeof keywords[0]; i++)
        if (word[0] == keywords[i].word[0] && version >= keywords[i].min_version && !strcmp(word, keywords[i].word))
            return keywords[i].kind;
    for (size_t i = 0; i < sizeof reserved / sizeof reserved[0]; i++)
        if (word[0] == reserved[i].word[0] && version >= reserved[i].min_version && !strcmp(word, reserved[i].word))
            return T_RESERVED;
    return T_IDENT;
}

bool sgl_glsl_lex(sgl_glsl_arena *a, const char *text, int version, const sgl_glsl_line_origin *origin,
                  int line_count, sgl_glsl_lex_result *out, sgl_glsl_log *log)
{
    lexer lx = {.a = a, .p = text, .line_start = text, .line = 1, .origin = origin,
                .line_count = line_count, .log = log, .ok = true};
    for (;;) {
        int c = (unsigned char)*lx.p;
        if (c == '\0')
            break;
        if (c == '\n') {
            lx.p++;
            lx.line++;
            lx.line_start = lx.p;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            lx.p++;
            continue;
        }
        /* The preprocessor removes comments; the lexer also takes text
         * that did not go through it (tests, the built-in declarations). */
        if (c == '/' && lx.p[1] == '/') {
            while (*lx.p && *lx.p != '\n')
                lx.p++;
            continue;
        }
        if (c == '/' && lx.p[1] == '*') {
            lx.p += 2;
            while (*lx.p && !(lx.p[0] == '*' && lx.p[1] == '/')) {
                if (*lx.p == '\n') {
                    lx.line++;
                    lx.line_start = lx.p + 1;
                }
                lx.p++;
            }
            if (*lx.p)
                lx.p += 2;
            continue;
        }
        if (isdigit(c) || (c == '.' && isdigit((unsigned char)lx.p[1]))) {
            lex_number(&lx, version);
            continue;
        }
        if (is_ident_start(c)) {
            const char *start = lx.p;
            while (is_ident((unsigned char)*lx.p))
                lx.p++;
            size_t n = (size_t)(lx.p - start);
            char *word = sgl_glsl_strdup(a, start, n);
            sgl_glsl_tok kind = lookup_word(word, version);
            sgl_glsl_token *t = push(&lx, kind, start);
            t->text = word;
            if (kind == T_BOOLCONST)
                t->v.b = word[0] == 't';
            if (kind == T_TYPE)
                t->type = sgl_glsl_type_by_name(word);
            continue;
        }
        size_t i;
        for (i = 0; i < sizeof operators / sizeof operators[0]; i++) {
            if (operators[i].s[0] != c)
                continue;
            size_t n = strlen(operators[i].s);
            if (!strncmp(lx.p, operators[i].s, n)) {
                push(&lx, operators[i].kind, lx.p);
                lx.p += n;
                break;
            }
        }
        if (i < sizeof operators / sizeof operators[0])
            continue;
        sgl_glsl_log_error(log, loc_at(&lx, lx.p), "syntax error, unexpected character '%c'",
                           isprint(c) ? c : '?');
        lx.ok = false;
        lx.p++;
    }
    push(&lx, T_EOF, lx.p);
    out->tokens = lx.toks;
    out->count = lx.n;
    return lx.ok;
}
