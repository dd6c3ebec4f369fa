/* libFuzzer harness for the command language: lexing, command lookup and
 * argument checking of arbitrary text. Commands are not executed (they may
 * touch files); the parsers are what reads untrusted text. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lang/command.h"
#include "lang/lexer.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = malloc(size + 1);
	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = 0;
	dva_script s;
	dva_err e;
	int line, col;
	if (dva_lex(text, "fuzz", 1, &s, &e, &line, &col) == 0) {
		for (size_t i = 0; i < s.ncmd; i++) {
			size_t nw, bad;
			const dva_cmd_entry *c = dva_cmd_lookup(&s.cmd[i], &nw, &bad, &e);
			if (!c)
				continue;
			dva_args a;
			long badtok;
			dva_args_parse(c, &s.cmd[i], nw, &a, &e, &badtok);
			dva_args_free(&a);
			char usage[1024];
			dva_cmd_usage(c, usage, sizeof usage);
		}
		dva_script_free(&s);
	}
	free(text);
	return 0;
}
