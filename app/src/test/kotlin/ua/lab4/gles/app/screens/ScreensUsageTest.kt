package ua.lab4.gles.app.screens

import java.io.File
import org.junit.Assert.assertEquals
import org.junit.Assert.assertNull
import org.junit.Test
import ua.lab4.gles.cli.Cli

/**
 * `./lab4 screens --help` prints app/help/screens.txt without building anything (a fresh clone answers at once):
 * that file must be what the program itself prints for `--help` (the [Cli] convention, as the desktop tools), and
 * a bad argument is refused in one line with exit 2. After changing an option, run this test with
 * `-Dlab4.updateHelp=true` to rewrite the file.
 */
class ScreensUsageTest {
    private val helpFile = listOf(File("help/screens.txt"), File("app/help/screens.txt")).first {
        it.parentFile.isDirectory
    }

    @Test
    fun `the committed help is the program's own usage`() {
        val usage = Cli.usage(PhoneScreensCommand())
        if (System.getProperty("lab4.updateHelp") == "true") helpFile.writeText(usage)
        assertEquals("$helpFile is stale: run with -Dlab4.updateHelp=true", usage, helpFile.readText())
        val help = Cli.parseCaptured(PhoneScreensCommand(), "--help")
        assertEquals(0, help.exitCode)
        assertEquals(usage, help.stdout)
    }

    @Test
    fun `a bad argument is one line on stderr with exit 2`() {
        for (args in listOf(
            arrayOf("--bogus"),
            arrayOf("--font", "9"),
            arrayOf("--device", "100x100"),
            arrayOf("--device", "tall")
        )) {
            val result = Cli.parseCaptured(PhoneScreensCommand(), *args)
            val what = args.joinToString(" ")
            assertEquals(what, Cli.BAD_ARGUMENT, result.exitCode)
            assertEquals("$what: ${result.stderr}", 1, result.stderr.trimEnd().lines().size)
            assertEquals(what, "", result.stdout)
        }
    }

    @Test
    fun `good arguments are taken`() {
        val command = PhoneScreensCommand()
        assertNull(Cli.parseCaptured(command, "--out", "x", "--device", "360x640", "--font", "2").exitCode)
        assertEquals(File("x"), command.out)
        assertEquals(360 to 640, command.device.width to command.device.height)
        assertEquals(2f, command.font)
    }
}
