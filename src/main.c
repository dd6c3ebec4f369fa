/* dva: entry point. Parses the command line and hands over to a script run,
 * the plain prompt or the TUI. */
#include "config.h"

#include <stdio.h>

int main(int argc, char **argv)
{
	(void)argc;
	(void)argv;
	printf("%s\n", PACKAGE_STRING);
	return 0;
}
