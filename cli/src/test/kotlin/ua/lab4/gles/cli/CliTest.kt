package ua.lab4.gles.cli

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Assertions.assertThrows
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import picocli.CommandLine.Command
import picocli.CommandLine.Mixin
import picocli.CommandLine.Option

/** The convention itself, on a tool of its own: help on stdout with 0, every kind of bad argument one line with 2. */
class CliTest {
    @Command(name = "demo", customSynopsis = ["./lab4 demo [--size WxH] [--count N]"])
    private class Demo : Cli.Tool {
        @Option(names = ["--size"], paramLabel = "WxH", description = ["a size"])
        var size = Size(16, 16)

        @Option(names = ["--count"], paramLabel = "N", description = ["how many, 1 to 9"])
        var count = 1

        @Mixin
        var help: HelpOption = HelpOption()

        var ran = false

        override fun check() = require(count in 1..9) { "--count wants 1 to 9, not $count" }

        override fun run() {
            ran = true
        }
    }

    @Test
    fun `--help and -h print the usage on stdout and exit 0`() {
        for (flag in listOf("--help", "-h")) {
            val result = Cli.parseCaptured(Demo(), flag)
            assertEquals(0, result.exitCode)
            assertEquals(Cli.usage(Demo()), result.stdout)
            assertTrue(result.stdout.startsWith("Usage: ./lab4 demo [--size WxH] [--count N]"), result.stdout)
            assertEquals("", result.stderr)
        }
    }

    @Test
    fun `every kind of bad argument is one line on stderr and exit 2, nothing on stdout`() {
        val bad = listOf(
            arrayOf("--bogus") to "Unknown option",
            arrayOf("--size") to "Missing required parameter",
            arrayOf("--size", "8x8") to "WxH wanted",
            arrayOf("--count", "many") to "--count",
            arrayOf("--count", "12") to "--count wants 1 to 9, not 12",
            arrayOf("extra") to "extra"
        )
        for ((args, says) in bad) {
            val what = args.joinToString(" ")
            val result = Cli.parseCaptured(Demo(), *args)
            assertEquals(Cli.BAD_ARGUMENT, result.exitCode, what)
            assertEquals(1, result.stderr.trimEnd().lines().size, "$what: ${result.stderr}")
            assertTrue(result.stderr.contains(says), "$what: ${result.stderr}")
            assertEquals("", result.stdout, what)
        }
    }

    @Test
    fun `good arguments are taken and the tool is left to run`() {
        val demo = Demo()
        assertNull(Cli.parseCaptured(demo, "--size", "320X640", "--count", "3").exitCode)
        assertEquals(Size(320, 640), demo.size)
        assertEquals(3, demo.count)
        assertEquals(false, demo.ran, "parse does not run the tool")
    }

    @Test
    fun `the option values parse their forms and name the form they want`() {
        assertEquals(Pixel(3, 4), Pixel.parse("3, 4"))
        assertEquals(Size(1080, 2400), Size.parse("1080x2400"))
        assertEquals(0.5f, Rgb.parse("0.5,1,0").rgb.x())
        assertEquals(-2f, Xyz.parse("-2,0,1e1").xyz.x())
        for (text in listOf("1,2,3", "-1,0", "x,y")) {
            assertThrows(IllegalArgumentException::class.java) {
                Pixel.parse(text)
            }
        }
        for (text in listOf("0,0,2", "NaN,0,0", "1,1")) {
            assertThrows(IllegalArgumentException::class.java) {
                Rgb.parse(text)
            }
        }
        assertThrows(IllegalArgumentException::class.java) { Xyz.parse("1,Infinity,0") }
        assertThrows(IllegalArgumentException::class.java) { Size.parse("10x10") }
    }
}
