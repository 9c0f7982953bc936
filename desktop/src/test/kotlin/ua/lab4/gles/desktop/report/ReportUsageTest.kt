package ua.lab4.gles.desktop.report

import java.io.File
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.desktop.runMain

/**
 * `./lab4 report --help` prints docs/report/usage.txt without building: it must be picocli's usage, word for word.
 * A bad argument is one line on stderr and exit code 2; --help exits 0.
 */
class ReportUsageTest {
    private val root = File("..").canonicalFile

    @Test
    fun `the committed usage is picocli's usage`() {
        assertEquals(
            ReportCommand.usage(),
            File(root, "docs/report/usage.txt").readText(),
            "docs/report/usage.txt is out of date: write ReportMain --help's output into it"
        )
    }

    @Test
    fun `a bad argument is one line and exit code 2, --help exit code 0`() {
        for (args in listOf(
            arrayOf("--lang", "fr"),
            arrayOf("--colour", "red"),
            arrayOf("--name"),
            arrayOf("--year", "twenty")
        )) {
            val result = runMain("ua.lab4.gles.desktop.report.ReportMain", *args)
            assertEquals(2, result.exitCode, args.toList().toString())
            val lines = result.stderr.trim().lines()
            assertEquals(1, lines.size, "one line for ${args.toList()}: ${result.stderr}")
            assertTrue(lines[0].isNotBlank(), result.stderr)
        }
        assertEquals(0, runMain("ua.lab4.gles.desktop.report.ReportMain", "--help").exitCode)
    }
}
