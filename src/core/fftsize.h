/* FFT lengths that FFTW transforms quickly: the smallest 2^a 3^b 5^c 7^d >= n. */
#ifndef DVA_FFTSIZE_H
#define DVA_FFTSIZE_H

#include <stddef.h>

static inline size_t dva_fft_size(size_t n)
{
	if (n < 2)
		return 2;
	for (size_t m = n + (n & 1);; m += 2) {
		size_t r = m;
		static const size_t p[] = {2, 3, 5, 7};
		for (int i = 0; i < 4; i++)
			while (r % p[i] == 0)
				r /= p[i];
		if (r == 1)
			return m;
	}
}

#endif
