package ua.lab4.gles.desktop.report

import java.awt.image.BufferedImage
import java.io.File
import java.nio.file.Path
import javax.imageio.ImageIO
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.io.TempDir

/**
 * The illustrations section end to end with some of the student's files: each figure without one says so in its
 * caption and in ONE warning line naming what was looked for; a mapped file and a chosen one of several are the
 * student's (no note in the caption); the probe figure (composed) has its probe table.
 */
class FigureCaptionsTest {
    @TempDir
    lateinit var dir: Path

    @Test
    fun `every simulated figure says so once, in its caption and in one line`() {
        val shots = File(dir.toFile(), "shots").apply { mkdirs() }
        for (name in listOf("diffuse-1.png", "diffuse-2.png", "Screenshot_20261221_101500.png")) {
            ImageIO.write(BufferedImage(60, 120, BufferedImage.TYPE_INT_RGB), "png", File(shots, name))
        }
        val request = ReportRequest(
            out = File(dir.toFile(), "out"),
            root = File("..").canonicalFile,
            screens = shots,
            screenFiles = mapOf("specular" to File(shots, "Screenshot_20261221_101500.png"))
        )
        val lines = mutableListOf<String>()
        val texts = ReportTexts.of(request.language)
        val figures = File(dir.toFile(), "figures")
        val section = IllustrationsSection(request, texts, ReportNumbers(), figures, lines::add)
        val file = File(dir.toFile(), "figures.docx")
        ReportDocument.fromReference().use { doc ->
            section.write(doc)
            doc.save(file)
        }
        val docx = DocxParts(file)
        val captions = docx.blocks.filter { docx.style(it) == "ImageCaption" }.map { docx.texts(it) }
        val warnings = lines.filter { it.contains("warning:") }
        val named = warnings.map { it.substringAfter("for the ").substringBefore(" figure") }
        assertEquals(listOf("menu", "pyramid", "cubes", "workbench"), named)
        for (figure in listOf("menu", "pyramid", "cubes", "workbench")) {
            assertTrue(warnings.any { it.contains(File(shots, figure).path + "*.png") }, "$figure: $warnings")
        }
        assertTrue(lines.any { it.contains("using diffuse-2.png (the highest number)") }, lines.toString())
        val simulated = captions.filter { it.endsWith("(змодельований екран, не знімок пристрою)") }
        assertEquals(4, simulated.size, "the menu, Pyramid, Nine Cubes and the probe figure: $captions")
        assertTrue(captions.any { it.matches(Regex("Рисунок \\d+ – Diffuse lighting")) }, "the student's: $captions")
        assertTrue(captions.any { it.matches(Regex("Рисунок \\d+ – Specular lighting")) }, "the mapped: $captions")
        assertTrue(captions.any { it.contains(Regex("– Pyramid: t = \\d,\\d; ")) }, "the moments: $captions")
        assertTrue(captions.any { it.contains("– Nine Cubes: до і після польоту") }, "the flight: $captions")
        assertTrue(docx.texts(docx.document).contains("Зонд у точці відблиску піраміди"), "the probe table is back")
        assertFalse(captions.any { it.contains(texts.ownAppShot.trim()) }, "no JSON beside these: not the app's shots")
    }
}
