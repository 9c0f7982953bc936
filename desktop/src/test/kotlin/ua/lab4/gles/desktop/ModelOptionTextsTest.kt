package ua.lab4.gles.desktop

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import picocli.CommandLine
import ua.lab4.gles.cli.Cli
import ua.lab4.gles.desktop.bench.BenchCommand
import ua.lab4.gles.desktop.preview.PreviewCommand
import ua.lab4.gles.desktop.preview.WorkbenchKeys
import ua.lab4.gles.desktop.shots.ShotsCommand
import ua.lab4.gles.engine.lighting.ModelOption

/**
 * The tools' texts of the lighting options are built from the engine's declarations ([ModelOption]): `shots` has
 * one flag per option with its name, words and description, in [ModelOption.SHOWN]'s order and nowhere else than
 * after --surface-color; the preview's key summary and the bench's description name each option. The committed help
 * texts (desktop/help), which HelpFilesTest keeps equal to picocli's output, follow the declarations.
 */
class ModelOptionTextsTest {
    @Test
    fun `shots has one flag per option, as the option declares it, in the order people read them`() {
        val spec = CommandLine(ShotsCommand()).commandSpec
        for (o in ModelOption.ALL) {
            val flag = spec.findOption(o.flag) ?: error("shots has no ${o.flag}")
            assertEquals(o.paramLabel, flag.paramLabel(), o.id)
            assertEquals(listOf(o.help), flag.description().toList(), o.id)
        }
        val names = spec.options().map { it.longestName() }
        val at = names.indexOf("--surface-color") + 1
        assertEquals(ModelOption.SHOWN.map { it.flag }, names.subList(at, at + ModelOption.SHOWN.size))
    }

    @Test
    fun `each option's words give its values, in order`() {
        for (o in ModelOption.ALL) {
            for ((i, word) in o.words.withIndex()) {
                val shots = ShotsCommand()
                CommandLine(shots).parseArgs("${o.flag}=${word.uppercase()}")
                assertEquals(listOf(o.values[i]), shots.model.values(), "${o.flag} $word")
            }
        }
    }

    @Test
    fun `the preview's keys and the bench's switches name each option as it declares`() {
        val part = ModelOption.SHOWN.joinToString(", ") { it.previewSummary }
        assertTrue(WorkbenchKeys.SUMMARY.contains("L/K colours, $part, P probe"), WorkbenchKeys.SUMMARY)
        val preview = Cli.usage(PreviewCommand()).replace("\n", " ")
        val bench = Cli.usage(BenchCommand()).replace("\n", " ")
        for (o in ModelOption.ALL) {
            assertTrue(preview.contains(o.previewSummary), o.id)
            assertTrue(bench.contains(o.benchLabel), o.id)
        }
    }
}
