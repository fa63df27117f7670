<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>DecisionReport</name>
    <message>
        <source>Decision report — %1</source>
        <translation>Entscheidungsbericht — %1</translation>
    </message>
    <message>
        <source>srs %1, variant %2, generated %3</source>
        <translation>srs %1, Variante %2, erstellt %3</translation>
    </message>
    <message>
        <source>Test frames</source>
        <translation>Testbilder</translation>
    </message>
    <message>
        <source>Correspondences</source>
        <translation>Korrespondenzen</translation>
    </message>
    <message>
        <source>Match statistic matrix Π_s (candidate yellow, Δ_s blue)</source>
        <translation>Match-Statistikmatrix Π_s (Kandidat gelb, Δ_s blau)</translation>
    </message>
    <message>
        <source>row</source>
        <translation>Zeile</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>k. A.</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>Δ_s (N% &gt; t_% among the N_top largest G_c)</source>
        <translation>Δ_s (N% &gt; t_% unter den N_top größten G_c)</translation>
    </message>
    <message>
        <source>Δ_s is empty: the scene is ambiguous (sec 6.2.4).</source>
        <translation>Δ_s ist leer: die Szene ist mehrdeutig (Abschn. 6.2.4).</translation>
    </message>
    <message>
        <source>rank</source>
        <translation>Rang</translation>
    </message>
    <message>
        <source>Π_s row</source>
        <translation>Π_s-Zeile</translation>
    </message>
    <message>
        <source>Threshold vector Ξ_s and the decision metric</source>
        <translation>Schwellenvektor Ξ_s und die Entscheidungsmetrik</translation>
    </message>
    <message>
        <source> &amp;nbsp; (ambiguous: D_min raised to D*_min)</source>
        <translation> &amp;nbsp; (mehrdeutig: D_min auf D*_min angehoben)</translation>
    </message>
    <message>
        <source>Explanation</source>
        <translation>Begründung</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>(not given)</source>
        <translation>(nicht angegeben)</translation>
    </message>
    <message>
        <source>%1: cannot write the report (%2)</source>
        <translation>%1: der Bericht kann nicht geschrieben werden (%2)</translation>
    </message>
    <message>
        <source>%1: cannot write the PDF</source>
        <translation>%1: das PDF kann nicht geschrieben werden</translation>
    </message>
</context>
<context>
    <name>srs::studio::Curation</name>
    <message>
        <source>Rename</source>
        <translation>Umbenennen</translation>
    </message>
    <message>
        <source>Set place</source>
        <translation>Ort setzen</translation>
    </message>
    <message>
        <source>Set tags</source>
        <translation>Schlagwörter setzen</translation>
    </message>
    <message>
        <source>Edit notes</source>
        <translation>Notizen bearbeiten</translation>
    </message>
    <message>
        <source>%1 “%2” → “%3”</source>
        <translation>%1 „%2“ → „%3“</translation>
    </message>
    <message numerus="yes">
        <source>Re-encode %n scene(s)</source>
        <translation>
            <numerusform>%n Szene neu kodieren</numerusform>
            <numerusform>%n Szenen neu kodieren</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>srs::studio::CurationView</name>
    <message>
        <source>Add the checked scenes</source>
        <translation>Markierte Szenen hinzufügen</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Import cancelled; nothing was added</source>
        <translation>Import abgebrochen; nichts wurde hinzugefügt</translation>
    </message>
    <message numerus="yes">
        <source>Import %n scene(s)</source>
        <translation>
            <numerusform>%n Szene importieren</numerusform>
            <numerusform>%n Szenen importieren</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Import cancelled after %n scene(s); those are kept</source>
        <translation>
            <numerusform>Import nach %n Szene abgebrochen; sie bleibt erhalten</numerusform>
            <numerusform>Import nach %n Szenen abgebrochen; diese bleiben erhalten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Imported %n scene(s)</source>
        <translation>
            <numerusform>%n Szene importiert</numerusform>
            <numerusform>%n Szenen importiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Re-encoding cancelled; nothing was changed</source>
        <translation>Neukodierung abgebrochen; nichts wurde geändert</translation>
    </message>
    <message numerus="yes">
        <source>Re-encoded %n scene(s)</source>
        <translation>
            <numerusform>%n Szene neu kodiert</numerusform>
            <numerusform>%n Szenen neu kodiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Search name, place, tag, notes</source>
        <translation>Name, Ort, Schlagwort, Notizen durchsuchen</translation>
    </message>
    <message>
        <source>List</source>
        <translation>Liste</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Raster</translation>
    </message>
    <message>
        <source>Thumbnails in a grid, or a list with every column</source>
        <translation>Vorschaubilder im Raster oder eine Liste mit allen Spalten</translation>
    </message>
    <message>
        <source>comma-separated</source>
        <translation>durch Kommas getrennt</translation>
    </message>
    <message>
        <source>tag</source>
        <translation>Schlagwort</translation>
    </message>
    <message>
        <source>Place</source>
        <translation>Ort</translation>
    </message>
    <message>
        <source>Tags</source>
        <translation>Schlagwörter</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>add</source>
        <translation>hinzufügen</translation>
    </message>
    <message>
        <source>name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>N_d</source>
        <translation>N_d</translation>
    </message>
    <message>
        <source>is this a new place?</source>
        <translation>ist das ein neuer Ort?</translation>
    </message>
    <message>
        <source>(any)</source>
        <translation>(alle)</translation>
    </message>
    <message>
        <source>File ▸ New database… or Open database… to curate one</source>
        <translation>Datei ▸ Neue Datenbank… oder Datenbank öffnen…, um eine zu pflegen</translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n scene(s)</source>
        <translation>
            <numerusform>%1 — %n Szene</numerusform>
            <numerusform>%1 — %n Szenen</numerusform>
        </translation>
    </message>
    <message>
        <source>Import images…</source>
        <translation>Bilder importieren…</translation>
    </message>
    <message>
        <source>One image (a single frame) or two (a sideways pair: f1 then f2)</source>
        <translation>Ein Bild (ein Einzelbild) oder zwei (ein seitliches Paar: f1, dann f2)</translation>
    </message>
    <message>
        <source>Import folder…</source>
        <translation>Ordner importieren…</translation>
    </message>
    <message>
        <source>A folder of scenes named by a pattern, e.g. *_left.* / *_right.* or */view1.* / */view5.*</source>
        <translation>Ein Ordner mit Szenen, die nach einem Muster benannt sind, z. B. *_left.* / *_right.* oder */view1.* / */view5.*</translation>
    </message>
    <message>
        <source>Import manifest…</source>
        <translation>Manifest importieren…</translation>
    </message>
    <message>
        <source>The references of a recognition manifest</source>
        <translation>Die Referenzen eines Erkennungsmanifests</translation>
    </message>
    <message>
        <source>review</source>
        <translation>prüfen</translation>
    </message>
    <message>
        <source>Checked: examine the imports first and choose what to add (scenes matching an existing reference are unchecked). Unchecked: add each new place as soon as it is encoded, skip those matching a reference.</source>
        <translation>Markiert: die Importe erst untersuchen und auswählen, was hinzukommt (Szenen, die einer vorhandenen Referenz entsprechen, sind nicht markiert). Nicht markiert: jeden neuen Ort hinzufügen, sobald er kodiert ist, und die überspringen, die einer Referenz entsprechen.</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>Umbenennen…</translation>
    </message>
    <message>
        <source>Rename the current scene (F2)</source>
        <translation>Die aktuelle Szene umbenennen (F2)</translation>
    </message>
    <message>
        <source>Tag…</source>
        <translation>Schlagwort…</translation>
    </message>
    <message>
        <source>Add tags to the selected scenes</source>
        <translation>Den ausgewählten Szenen Schlagwörter hinzufügen</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Delete the selected scenes (Del)</source>
        <translation>Die ausgewählten Szenen löschen (Entf)</translation>
    </message>
    <message>
        <source>Re-encode…</source>
        <translation>Neu kodieren…</translation>
    </message>
    <message>
        <source>Re-encode the selected scenes from their frames with other parameters</source>
        <translation>Die ausgewählten Szenen aus ihren Bildern mit anderen Parametern neu kodieren</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>No scene selected</source>
        <translation>Keine Szene ausgewählt</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; — %2, N_d = %3%4</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; — %2, N_d = %3%4</translation>
    </message>
    <message>
        <source>pair</source>
        <translation>Paar</translation>
    </message>
    <message>
        <source>single frame</source>
        <translation>Einzelbild</translation>
    </message>
    <message numerus="yes">
        <source> (%n selected)</source>
        <translation>
            <numerusform> (%n ausgewählt)</numerusform>
            <numerusform> (%n ausgewählt)</numerusform>
        </translation>
    </message>
    <message>
        <source>Edit “%1”</source>
        <translation>„%1“ bearbeiten</translation>
    </message>
    <message>
        <source>no reference database is open</source>
        <translation>keine Referenzdatenbank ist geöffnet</translation>
    </message>
    <message>
        <source>wait until the running import or re-encoding ends</source>
        <translation>warten, bis der laufende Import oder die Neukodierung endet</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n scene(s)</source>
        <translation>
            <numerusform>%n Szene löschen</numerusform>
            <numerusform>%n Szenen löschen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Examining %n scene(s): encoding, and asking the database whether each is a new place…</source>
        <translation>
            <numerusform>%n Szene wird untersucht: kodieren und die Datenbank fragen, ob sie ein neuer Ort ist…</numerusform>
            <numerusform>%n Szenen werden untersucht: kodieren und die Datenbank fragen, ob jede ein neuer Ort ist…</numerusform>
        </translation>
    </message>
    <message>
        <source>Examining %1 (%2 of %3)…</source>
        <translation>Untersuche %1 (%2 von %3)…</translation>
    </message>
    <message>
        <source>cannot be encoded: %1</source>
        <translation>kann nicht kodiert werden: %1</translation>
    </message>
    <message>
        <source>no — the SRS accepts “%1” (G_cand %2, D_t %3, D_min %4%5)</source>
        <translation>nein — die SRS akzeptiert „%1“ (G_cand %2, D_t %3, D_min %4%5)</translation>
    </message>
    <message>
        <source>, Δ_s empty: ambiguous</source>
        <translation>, Δ_s leer: mehrdeutig</translation>
    </message>
    <message>
        <source>yes — the database is empty</source>
        <translation>ja — die Datenbank ist leer</translation>
    </message>
    <message>
        <source>yes — the SRS rejects every reference (G_cand %1)</source>
        <translation>ja — die SRS lehnt jede Referenz ab (G_cand %1)</translation>
    </message>
    <message>
        <source>Skipped files: %1</source>
        <translation>Übersprungene Dateien: %1</translation>
    </message>
    <message>
        <source>Import review</source>
        <translation>Importprüfung</translation>
    </message>
    <message>
        <source>Import examined: %1 of %2 match an existing reference</source>
        <translation>Import untersucht: %1 von %2 entsprechen einer vorhandenen Referenz</translation>
    </message>
    <message>
        <source>Import discarded; nothing was added</source>
        <translation>Import verworfen; nichts wurde hinzugefügt</translation>
    </message>
    <message numerus="yes">
        <source>Adding %n scene(s), one transaction each…</source>
        <translation>
            <numerusform>%n Szene wird hinzugefügt, eine Transaktion je Szene…</numerusform>
            <numerusform>%n Szenen werden hinzugefügt, eine Transaktion je Szene…</numerusform>
        </translation>
    </message>
    <message>
        <source>Adding %1 (%2 of %3)…</source>
        <translation>Füge %1 hinzu (%2 von %3)…</translation>
    </message>
    <message>
        <source>re-encode: select scenes of an open database (and wait for running work)</source>
        <translation>Neu kodieren: Szenen einer geöffneten Datenbank auswählen (und laufende Arbeit abwarten)</translation>
    </message>
    <message numerus="yes">
        <source>Re-encoding %n scene(s) from their frames…</source>
        <translation>
            <numerusform>%n Szene wird aus ihren Bildern neu kodiert…</numerusform>
            <numerusform>%n Szenen werden aus ihren Bildern neu kodiert…</numerusform>
        </translation>
    </message>
    <message>
        <source>Re-encoding %1 (%2 of %3)…</source>
        <translation>Kodiere %1 neu (%2 von %3)…</translation>
    </message>
    <message>
        <source>Import a scene: one image, or two (f1 then f2, camera moved sideways)</source>
        <translation>Eine Szene importieren: ein Bild oder zwei (f1, dann f2, Kamera seitlich bewegt)</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.ppm *.pgm *.bmp *.tif *.tiff *.webp);;All files (*)</source>
        <translation>Bilder (*.png *.jpg *.jpeg *.ppm *.pgm *.bmp *.tif *.tiff *.webp);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Import a folder of scenes</source>
        <translation>Einen Ordner mit Szenen importieren</translation>
    </message>
    <message>
        <source>Naming pattern</source>
        <translation>Namensmuster</translation>
    </message>
    <message>
        <source>Globs over the paths inside the folder: * matches any run of characters but &apos;/&apos;, ? one; the first * names the scene. An empty f2 pattern: single-frame scenes.</source>
        <translation>Platzhalter über die Pfade im Ordner: * passt auf eine beliebige Zeichenfolge ohne &apos;/&apos;, ? auf ein Zeichen; der erste * benennt die Szene. Ein leeres f2-Muster: Einzelbild-Szenen.</translation>
    </message>
    <message>
        <source>f1</source>
        <translation>f1</translation>
    </message>
    <message>
        <source>f2</source>
        <translation>f2</translation>
    </message>
    <message>
        <source>Import the references of a manifest</source>
        <translation>Die Referenzen eines Manifests importieren</translation>
    </message>
    <message>
        <source>Manifests (*.json);;All files (*)</source>
        <translation>Manifeste (*.json);;Alle Dateien (*)</translation>
    </message>
    <message numerus="yes">
        <source>Re-encode %n scene(s)</source>
        <translation>
            <numerusform>%n Szene neu kodieren</numerusform>
            <numerusform>%n Szenen neu kodieren</numerusform>
        </translation>
    </message>
    <message>
        <source>The parameters of the new encoding (JSON; see docs/parameters.md):</source>
        <translation>Die Parameter der neuen Kodierung (JSON; siehe docs/parameters.md):</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Umbenennen</translation>
    </message>
    <message>
        <source>New name:</source>
        <translation>Neuer Name:</translation>
    </message>
    <message numerus="yes">
        <source>Tag %n scene(s)</source>
        <translation>
            <numerusform>%n Szene verschlagworten</numerusform>
            <numerusform>%n Szenen verschlagworten</numerusform>
        </translation>
    </message>
    <message>
        <source>Tags to add (comma-separated):</source>
        <translation>Hinzuzufügende Schlagwörter (durch Kommas getrennt):</translation>
    </message>
    <message>
        <source>Delete scenes</source>
        <translation>Szenen löschen</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n scene(s) from the database? (Undo brings them back.)</source>
        <translation>
            <numerusform>%n Szene aus der Datenbank löschen? („Rückgängig“ holt sie zurück.)</numerusform>
            <numerusform>%n Szenen aus der Datenbank löschen? („Rückgängig“ holt sie zurück.)</numerusform>
        </translation>
    </message>
    <message>
        <source>no — the SRS accepts “%1”, imported above (G_cand %2, D_t %3, D_min %4%5)</source>
        <translation>nein — die SRS akzeptiert „%1“, weiter oben importiert (G_cand %2, D_t %3, D_min %4%5)</translation>
    </message>
    <message numerus="yes">
        <source>%n scene(s) examined: %1 match a reference already in the database, %2 a scene imported before them, %3 cannot be encoded. Check what to add.</source>
        <translation>
            <numerusform>%n Szene untersucht: %1 entspricht einer Referenz, die schon in der Datenbank ist, %2 einer zuvor importierten Szene, %3 kann nicht kodiert werden. Markieren Sie, was hinzukommt.</numerusform>
            <numerusform>%n Szenen untersucht: %1 entsprechen einer Referenz, die schon in der Datenbank ist, %2 einer zuvor importierten Szene, %3 können nicht kodiert werden. Markieren Sie, was hinzukommt.</numerusform>
        </translation>
    </message>
    <message>
        <source>re-encode: these parameters change the database&apos;s encoding (%1; the database&apos;s parameters: %2). A database never mixes encodings: select every scene to re-encode them all, or leave those keys as they are.</source>
        <translation>Neu kodieren: diese Parameter ändern die Kodierung der Datenbank (%1; die Parameter der Datenbank: %2). Eine Datenbank mischt nie Kodierungen: wählen Sie jede Szene, um alle neu zu kodieren, oder lassen Sie diese Schlüssel, wie sie sind.</translation>
    </message>
</context>
<context>
    <name>srs::studio::InspectorView</name>
    <message>
        <source>beside f1</source>
        <translation>neben f1</translation>
    </message>
    <message>
        <source>Show f1 beside the stage, zoom and pan synchronised</source>
        <translation>f1 neben der Stufe zeigen, Zoom und Verschiebung synchronisiert</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Reference scenes</source>
        <translation>Referenzszenen</translation>
    </message>
    <message>
        <source>%1 — pick a scene</source>
        <translation>%1 — wählen Sie eine Szene</translation>
    </message>
    <message>
        <source>%1
%2 keypoints%3</source>
        <translation>%1
%2 Schlüsselpunkte%3</translation>
    </message>
    <message>
        <source>, depth</source>
        <translation>, Tiefe</translation>
    </message>
    <message>
        <source>%1 — encoding…</source>
        <translation>%1 — wird kodiert…</translation>
    </message>
    <message>
        <source>Encoding %1 from its frames</source>
        <translation>Kodiere %1 aus seinen Bildern</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>Encoding cancelled</source>
        <translation>Kodierung abgebrochen</translation>
    </message>
    <message>
        <source>%1 — cannot encode</source>
        <translation>%1 — Kodierung nicht möglich</translation>
    </message>
    <message>
        <source>%1 — %2 stages, encoded in %3 ms</source>
        <translation>%1 — %2 Stufen, kodiert in %3 ms</translation>
    </message>
    <message>
        <source>Encoded %1 (%2 ms)</source>
        <translation>%1 kodiert (%2 ms)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>srs::studio::Language</name>
    <message>
        <source>System</source>
        <translation>System</translation>
    </message>
</context>
<context>
    <name>srs::studio::MainWindow</name>
    <message>
        <source>Appendix C.1 — positive (Nat2_14)</source>
        <translation>Anhang C.1 — positiv (Nat2_14)</translation>
    </message>
    <message>
        <source>Appendix C.2 — negative (Nat2_66a)</source>
        <translation>Anhang C.2 — negativ (Nat2_66a)</translation>
    </message>
    <message>
        <source>Appendix C.3.1 — ambiguous, rejected (Nat2_38a)</source>
        <translation>Anhang C.3.1 — mehrdeutig, abgelehnt (Nat2_38a)</translation>
    </message>
    <message>
        <source>Appendix C.3.2 — ambiguous, accepted (Nat27a, D*_min = 0.03)</source>
        <translation>Anhang C.3.2 — mehrdeutig, akzeptiert (Nat27a, D*_min = 0.03)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open Π_s table…</source>
        <translation>Π_s-Tabelle &amp;öffnen…</translation>
    </message>
    <message>
        <source>Open Π_s table</source>
        <translation>Π_s-Tabelle öffnen</translation>
    </message>
    <message>
        <source>CSV tables (*.csv);;All files (*)</source>
        <translation>CSV-Tabellen (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;New database…</source>
        <translation>&amp;Neue Datenbank…</translation>
    </message>
    <message>
        <source>New reference database</source>
        <translation>Neue Referenzdatenbank</translation>
    </message>
    <message>
        <source>Reference databases (*.srsdb)</source>
        <translation>Referenzdatenbanken (*.srsdb)</translation>
    </message>
    <message>
        <source>Open &amp;database…</source>
        <translation>&amp;Datenbank öffnen…</translation>
    </message>
    <message>
        <source>Open reference database</source>
        <translation>Referenzdatenbank öffnen</translation>
    </message>
    <message>
        <source>Reference databases (*.srsdb);;All files (*)</source>
        <translation>Referenzdatenbanken (*.srsdb);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open d&amp;emo database</source>
        <translation>D&amp;emo-Datenbank öffnen</translation>
    </message>
    <message>
        <source>Open &amp;test set…</source>
        <translation>Test&amp;satz öffnen…</translation>
    </message>
    <message>
        <source>Open test set (recognition manifest)</source>
        <translation>Testsatz öffnen (Erkennungsmanifest)</translation>
    </message>
    <message>
        <source>Manifests (*.json);;All files (*)</source>
        <translation>Manifeste (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open demo test &amp;set</source>
        <translation>Demo-&amp;Testsatz öffnen</translation>
    </message>
    <message>
        <source>&amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Rückgängig: %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Wiederholen: %1</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Decision</source>
        <translation>&amp;Entscheidung</translation>
    </message>
    <message>
        <source>&amp;Inspector</source>
        <translation>&amp;Inspektor</translation>
    </message>
    <message>
        <source>&amp;Query</source>
        <translation>&amp;Abfrage</translation>
    </message>
    <message>
        <source>&amp;Stepper</source>
        <translation>D&amp;urchlauf</translation>
    </message>
    <message>
        <source>Data&amp;base</source>
        <translation>&amp;Datenbank</translation>
    </message>
    <message>
        <source>&amp;3-D Scene matrices</source>
        <translation>&amp;3-D-Szenenmatrizen</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About srs-studio</source>
        <translation>Ü&amp;ber srs-studio</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>The language &quot;%1&quot; is not available (%2)</source>
        <translation>Die Sprache „%1“ ist nicht verfügbar (%2)</translation>
    </message>
    <message>
        <source>srs-studio — Scene Recognition Strategy workbench</source>
        <translation>srs-studio — Werkbank der Scene Recognition Strategy</translation>
    </message>
    <message>
        <source>srs-studio — %1</source>
        <translation>srs-studio — %1</translation>
    </message>
    <message>
        <source>Demo decision:</source>
        <translation>Demo-Entscheidung:</translation>
    </message>
    <message>
        <source>Decision</source>
        <translation>Entscheidung</translation>
    </message>
    <message>
        <source>Inspector</source>
        <translation>Inspektor</translation>
    </message>
    <message>
        <source>Query</source>
        <translation>Abfrage</translation>
    </message>
    <message>
        <source>Stepper</source>
        <translation>Durchlauf</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Datenbank</translation>
    </message>
    <message>
        <source>3-D</source>
        <translation>3-D</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>About srs-studio</source>
        <translation>Über srs-studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;srs-studio %1&lt;/h3&gt;&lt;p&gt;A workbench for the Scene Recognition Strategy of Teo Ching Lik&apos;s thesis (NUS): saliency with long edges and skyline, salient SURF keypoints in H, S and V, ordinal depth from a sideways pair, the Global Configuration Coefficient and the adaptive decision threshold.&lt;/p&gt;&lt;p&gt;See why a scene is accepted or rejected.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;srs-studio %1&lt;/h3&gt;&lt;p&gt;Eine Werkbank für die Scene Recognition Strategy aus der Dissertation von Teo Ching Lik (NUS): Salienz mit langen Kanten und Skyline, saliente SURF-Schlüsselpunkte in H, S und V, ordinale Tiefe aus einem seitlichen Bildpaar, der Global Configuration Coefficient und die adaptive Entscheidungsschwelle.&lt;/p&gt;&lt;p&gt;Sehen Sie, warum eine Szene akzeptiert oder abgelehnt wird.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Decided %1</source>
        <translation>Entschieden: %1</translation>
    </message>
    <message>
        <source>srs-studio</source>
        <translation>srs-studio</translation>
    </message>
    <message>
        <source>&amp;%1 %2 (test set)</source>
        <translation>&amp;%1 %2 (Testsatz)</translation>
    </message>
    <message>
        <source>&amp;%1 %2 (database)</source>
        <translation>&amp;%1 %2 (Datenbank)</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>&amp;Clear the list</source>
        <translation>Liste &amp;leeren</translation>
    </message>
    <message>
        <source>Opened %1: %2 reference scenes</source>
        <translation>%1 geöffnet: %2 Referenzszenen</translation>
    </message>
    <message>
        <source>Created %1: import scenes with the Database tab</source>
        <translation>%1 angelegt: Szenen im Reiter Datenbank importieren</translation>
    </message>
    <message>
        <source>%1: %2 reference scenes</source>
        <translation>%1: %2 Referenzszenen</translation>
    </message>
    <message>
        <source>Building the demo database %1 from the opencv-doc photos…</source>
        <translation>Die Demo-Datenbank %1 wird aus den opencv-doc-Fotos erstellt…</translation>
    </message>
    <message>
        <source>Building the demo database: encoding %1…</source>
        <translation>Demo-Datenbank wird erstellt: kodiere %1…</translation>
    </message>
    <message>
        <source>Demo database cancelled; nothing was written to %1</source>
        <translation>Demo-Datenbank abgebrochen; nichts wurde nach %1 geschrieben</translation>
    </message>
    <message>
        <source>unknown view &quot;%1&quot; (decision, inspector, query, stepper, curation, scene3d)</source>
        <translation>unbekannte Ansicht „%1“ (decision, inspector, query, stepper, curation, scene3d)</translation>
    </message>
    <message>
        <source>timed out building the database</source>
        <translation>Zeitüberschreitung beim Erstellen der Datenbank</translation>
    </message>
    <message>
        <source>no reference database is open (--db FILE)</source>
        <translation>keine Referenzdatenbank ist geöffnet (--db DATEI)</translation>
    </message>
    <message>
        <source>timed out comparing %1 with %2</source>
        <translation>Zeitüberschreitung beim Vergleich von %1 mit %2</translation>
    </message>
    <message>
        <source>%1: no scene &quot;%2&quot; in the database</source>
        <translation>%1: keine Szene „%2“ in der Datenbank</translation>
    </message>
    <message>
        <source>timed out encoding %1</source>
        <translation>Zeitüberschreitung beim Kodieren von %1</translation>
    </message>
    <message>
        <source>no test scene &quot;%1&quot; (--scene names a test of --tests, or a reference)</source>
        <translation>keine Testszene „%1“ (--scene nennt einen Test aus --tests oder eine Referenz)</translation>
    </message>
    <message>
        <source>timed out querying %1</source>
        <translation>Zeitüberschreitung bei der Abfrage von %1</translation>
    </message>
    <message>
        <source>timed out deciding %1</source>
        <translation>Zeitüberschreitung beim Entscheiden von %1</translation>
    </message>
    <message>
        <source>%1: no test &quot;%2&quot;</source>
        <translation>%1: kein Test „%2“</translation>
    </message>
    <message>
        <source>Reading %1 again…</source>
        <translation>%1 wird erneut gelesen…</translation>
    </message>
    <message>
        <source>&amp;Guide</source>
        <translation>&amp;Anleitung</translation>
    </message>
    <message>
        <source>srs-studio guide</source>
        <translation>srs-studio-Anleitung</translation>
    </message>
    <message>
        <source>&amp;Inspect image(s)…</source>
        <translation>Bild(er) &amp;inspizieren…</translation>
    </message>
    <message>
        <source>Inspect a test scene: one frame, or f1 and f2 of a sideways pair</source>
        <translation>Eine Testszene inspizieren: ein Bild, oder f1 und f2 eines seitlichen Paares</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.bmp *.ppm);;All files (*)</source>
        <translation>Bilder (*.png *.jpg *.jpeg *.tif *.tiff *.bmp *.ppm);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>no scene &quot;%1&quot; in the database or in %2</source>
        <translation>keine Szene &quot;%1&quot; in der Datenbank oder in %2</translation>
    </message>
    <message>
        <source>test %1</source>
        <translation>Test %1</translation>
    </message>
    <message>
        <source>Inspect image(s): choose one frame, or f1 and f2 of a sideways pair (%1 chosen)</source>
        <translation>Bild(er) inspizieren: ein Bild wählen, oder f1 und f2 eines seitlichen Paares (%1 gewählt)</translation>
    </message>
    <message>
        <source>&amp;Log</source>
        <translation>&amp;Protokoll</translation>
    </message>
    <message>
        <source>studio</source>
        <translation>Studio</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Log: %1 ⚠, %2 ✖</source>
        <translation>Protokoll: %1 ⚠, %2 ✖</translation>
    </message>
    <message>
        <source>The session&apos;s log: every warning and error of the views</source>
        <translation>Das Protokoll der Sitzung: jede Warnung und jeder Fehler der Ansichten</translation>
    </message>
    <message>
        <source>Bringing the decision calibration of %1 up to date…</source>
        <translation>Die Entscheidungskalibrierung von %1 wird aktualisiert…</translation>
    </message>
    <message>
        <source>Calibrating</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>Calibration of %1 cancelled: the stored one is unchanged, and the next query brings it up to date</source>
        <translation>Kalibrierung von %1 abgebrochen: die gespeicherte ist unverändert, die nächste Anfrage aktualisiert sie</translation>
    </message>
    <message>
        <source>Decision calibration of %1 up to date: %2 comparisons, %3 of them reused</source>
        <translation>Entscheidungskalibrierung von %1 aktuell: %2 Vergleiche, %3 davon wiederverwendet</translation>
    </message>
    <message>
        <source>Another program broke the studio&apos;s hold on %1: your last edit was not saved, and the studio writes nothing more to it. Reopen the database (File ▸ Reopen database) to go on.</source>
        <translation>Ein anderes Programm hat den Halt des Studios an %1 gebrochen: Ihre letzte Änderung wurde nicht gespeichert, und das Studio schreibt nichts mehr hinein. Öffnen Sie die Datenbank erneut (Datei ▸ Datenbank erneut öffnen), um weiterzuarbeiten.</translation>
    </message>
    <message>
        <source>Reopen</source>
        <translation>Erneut öffnen</translation>
    </message>
    <message>
        <source>Recover every scene that can still be read into a new database? The damaged file is only read, never changed.</source>
        <translation>Jede noch lesbare Szene in eine neue Datenbank retten? Die beschädigte Datei wird nur gelesen, nie verändert.</translation>
    </message>
    <message>
        <source>Recover…</source>
        <translation>Retten…</translation>
    </message>
    <message>
        <source>Recovered database</source>
        <translation>Gerettete Datenbank</translation>
    </message>
    <message>
        <source>Recovering the scenes of %1 into %2…</source>
        <translation>Die Szenen von %1 werden nach %2 gerettet…</translation>
    </message>
    <message>
        <source>Recovering</source>
        <translation>Rettung</translation>
    </message>
    <message>
        <source>Recovered %1 of %2 scenes of %3 into %4.</source>
        <translation>%1 von %2 Szenen von %3 nach %4 gerettet.</translation>
    </message>
    <message>
        <source>scene %1 (&quot;%2&quot;): %3</source>
        <translation>Szene %1 („%2“): %3</translation>
    </message>
    <message>
        <source>Could not read: %1</source>
        <translation>Nicht lesbar: %1</translation>
    </message>
    <message>
        <source>Reopen data&amp;base</source>
        <translation>Daten&amp;bank erneut öffnen</translation>
    </message>
    <message>
        <source>Recovery into %1 cancelled: nothing was kept</source>
        <translation>Rettung nach %1 abgebrochen: nichts wurde behalten</translation>
    </message>
</context>
<context>
    <name>srs::studio::QueryView</name>
    <message>
        <source>Test frame</source>
        <translation>Testbild</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.bmp);;All files (*)</source>
        <translation>Bilder (*.png *.jpg *.jpeg *.tif *.tiff *.bmp);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;Query</source>
        <translation>&amp;Abfragen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Export report…</source>
        <translation>Bericht exportieren…</translation>
    </message>
    <message>
        <source>A one-page report of this decision: the test frames, the correspondences shown, Π_s, Δ_s, Ξ_s, the explanation and the parameters (HTML or PDF)</source>
        <translation>Ein einseitiger Bericht dieser Entscheidung: die Testbilder, die gezeigten Korrespondenzen, Π_s, Δ_s, Ξ_s, die Begründung und die Parameter (HTML oder PDF)</translation>
    </message>
    <message>
        <source>test frame f1</source>
        <translation>Testbild f1</translation>
    </message>
    <message>
        <source>f2 (optional: camera moved sideways)</source>
        <translation>f2 (optional: Kamera seitlich bewegt)</translation>
    </message>
    <message>
        <source>Choose the test frame f1</source>
        <translation>Das Testbild f1 wählen</translation>
    </message>
    <message>
        <source>Choose the test frame f2</source>
        <translation>Das Testbild f2 wählen</translation>
    </message>
    <message>
        <source>Test scene:</source>
        <translation>Testszene:</translation>
    </message>
    <message>
        <source>Query a test scene against %1 (%2 references)</source>
        <translation>Eine Testszene gegen %1 abfragen (%2 Referenzen)</translation>
    </message>
    <message>
        <source>No database is open</source>
        <translation>Keine Datenbank ist geöffnet</translation>
    </message>
    <message>
        <source>Querying %1 against %2 references</source>
        <translation>Frage %1 gegen %2 Referenzen ab</translation>
    </message>
    <message>
        <source>Query cancelled</source>
        <translation>Abfrage abgebrochen</translation>
    </message>
    <message>
        <source>%1 — encoded in %2 ms, queried in %3 ms</source>
        <translation>%1 — kodiert in %2 ms, abgefragt in %3 ms</translation>
    </message>
    <message>
        <source>test | %1: reference frame unreadable (%2)</source>
        <translation>Test | %1: Referenzbild nicht lesbar (%2)</translation>
    </message>
    <message>
        <source>test (left) | &lt;b&gt;%1&lt;/b&gt; (right): %2 verified matches shown, N% = %3, G_c = %4</source>
        <translation>Test (links) | &lt;b&gt;%1&lt;/b&gt; (rechts): %2 verifizierte Übereinstimmungen gezeigt, N% = %3, G_c = %4</translation>
    </message>
    <message>
        <source>No query result to report</source>
        <translation>Kein Abfrageergebnis für einen Bericht</translation>
    </message>
    <message>
        <source>test (left) | %1 (right): %2 verified matches shown (channels %3), N% = %4, G_c = %5</source>
        <translation>Test (links) | %1 (rechts): %2 verifizierte Übereinstimmungen gezeigt (Kanäle %3), N% = %4, G_c = %5</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>test frames</source>
        <translation>Testbilder</translation>
    </message>
    <message>
        <source>database</source>
        <translation>Datenbank</translation>
    </message>
    <message>
        <source>%1 (%2 references)</source>
        <translation>%1 (%2 Referenzen)</translation>
    </message>
    <message>
        <source>RANSAC seed</source>
        <translation>RANSAC-Startwert</translation>
    </message>
    <message>
        <source>timings</source>
        <translation>Zeiten</translation>
    </message>
    <message>
        <source>encoded in %1 ms, queried in %2 ms</source>
        <translation>kodiert in %1 ms, abgefragt in %2 ms</translation>
    </message>
    <message>
        <source>No query result to export</source>
        <translation>Kein Abfrageergebnis zum Exportieren</translation>
    </message>
    <message>
        <source>Export decision report</source>
        <translation>Entscheidungsbericht exportieren</translation>
    </message>
    <message>
        <source>HTML (*.html);;PDF (*.pdf)</source>
        <translation>HTML (*.html);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Bericht nach %1 geschrieben</translation>
    </message>
    <message>
        <source>Inspect test</source>
        <translation>Test inspizieren</translation>
    </message>
    <message>
        <source>Every stage of the test scene&apos;s encoding in the Inspector</source>
        <translation>Jede Stufe der Kodierung der Testszene im Inspektor</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>srs::studio::Scene3dView</name>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <source>depth layer</source>
        <translation>Tiefenschicht</translation>
    </message>
    <message>
        <source>Reset camera</source>
        <translation>Kamera zurücksetzen</translation>
    </message>
    <message>
        <source>Scene:</source>
        <translation>Szene:</translation>
    </message>
    <message>
        <source>Candidate:</source>
        <translation>Kandidat:</translation>
    </message>
    <message>
        <source>Colour by:</source>
        <translation>Färben nach:</translation>
    </message>
    <message>
        <source>Click a point to see its keypoint in the frame.</source>
        <translation>Klicken Sie auf einen Punkt, um seinen Schlüsselpunkt im Bild zu sehen.</translation>
    </message>
    <message>
        <source>%1 has no scenes</source>
        <translation>%1 hat keine Szenen</translation>
    </message>
    <message>
        <source>No database is open</source>
        <translation>Keine Datenbank ist geöffnet</translation>
    </message>
    <message>
        <source>No scene &quot;%1&quot; in %2</source>
        <translation>Keine Szene „%1“ in %2</translation>
    </message>
    <message>
        <source>No candidate scene &quot;%1&quot; in %2</source>
        <translation>Keine Kandidatenszene „%1“ in %2</translation>
    </message>
    <message>
        <source>%1: %2 H, %3 S, %4 V keypoints%5</source>
        <translation>%1: %2 H-, %3 S-, %4 V-Schlüsselpunkte%5</translation>
    </message>
    <message>
        <source>, %1 depth layers</source>
        <translation>, %1 Tiefenschichten</translation>
    </message>
    <message>
        <source>, no depth (z = 0)</source>
        <translation>, keine Tiefe (z = 0)</translation>
    </message>
    <message>
        <source>%1 — matching with %2 …</source>
        <translation>%1 — Abgleich mit %2 …</translation>
    </message>
    <message>
        <source>Matching %1 with %2</source>
        <translation>Gleiche %1 mit %2 ab</translation>
    </message>
    <message>
        <source>%1 (left) | %2 (right): %3 verified correspondences (H %4/%5, S %6/%7, V %8/%9 verified/matched), compared in %10 ms</source>
        <translation>%1 (links) | %2 (rechts): %3 verifizierte Korrespondenzen (H %4/%5, S %6/%7, V %8/%9 verifiziert/zugeordnet), verglichen in %10 ms</translation>
    </message>
    <message>
        <source>the scene records no frame</source>
        <translation>die Szene verzeichnet kein Bild</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; %2 row %3: x %4, y %5, d_prox %6 (layer %7 of %8), scale %9, strength %10</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; %2 Zeile %3: x %4, y %5, d_prox %6 (Schicht %7 von %8), Skala %9, Stärke %10</translation>
    </message>
    <message>
        <source> — no depth in this scene</source>
        <translation> — keine Tiefe in dieser Szene</translation>
    </message>
    <message>
        <source> — frame unreadable (%1)</source>
        <translation> — Bild nicht lesbar (%1)</translation>
    </message>
</context>
<context>
    <name>srs::studio::SessionLog</name>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
</context>
<context>
    <name>srs::studio::Stages</name>
    <message>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Composite features</source>
        <translation>Zusammengesetzte Merkmale</translation>
    </message>
    <message>
        <source>composite feature %1</source>
        <translation>zusammengesetztes Merkmal %1</translation>
    </message>
    <message>
        <source>Pyramid levels</source>
        <translation>Pyramidenstufen</translation>
    </message>
    <message>
        <source>%1, level %2 of %3</source>
        <translation>%1, Stufe %2 von %3</translation>
    </message>
    <message>
        <source>Difference maps</source>
        <translation>Differenzkarten</translation>
    </message>
    <message>
        <source>c = %1, s = %2 (eq 4.2)</source>
        <translation>c = %1, s = %2 (Gl. 4.2)</translation>
    </message>
    <message>
        <source>Conspicuity maps</source>
        <translation>Auffälligkeitskarten</translation>
    </message>
    <message>
        <source>H(C^%1) = %2 bits: its weight in eq 4.4</source>
        <translation>H(C^%1) = %2 Bit: ihr Gewicht in Gl. 4.4</translation>
    </message>
    <message>
        <source>Saliency</source>
        <translation>Salienz</translation>
    </message>
    <message>
        <source>saliency map (eq 4.4)</source>
        <translation>Salienzkarte (Gl. 4.4)</translation>
    </message>
    <message>
        <source>sparse ordinal proximity at the flows of pass (a) (eq 5.7)</source>
        <translation>dünn besetzte ordinale Nähe an den Flüssen von Durchgang (a) (Gl. 5.7)</translation>
    </message>
    <message>
        <source>dense ordinal proximity, nearer = larger (eq 5.7)</source>
        <translation>dichte ordinale Nähe, näher = größer (Gl. 5.7)</translation>
    </message>
    <message>
        <source>dense ordinal proximity</source>
        <translation>dichte ordinale Nähe</translation>
    </message>
    <message>
        <source>depth-weighted saliency D̂_prox × S_m (eq 4.5)</source>
        <translation>tiefengewichtete Salienz D̂_prox × S_m (Gl. 4.5)</translation>
    </message>
    <message>
        <source>single frame: S_dm = S_m</source>
        <translation>Einzelbild: S_dm = S_m</translation>
    </message>
    <message>
        <source>ROI extraction</source>
        <translation>ROI-Extraktion</translation>
    </message>
    <message>
        <source>S_dm (8 bit)</source>
        <translation>S_dm (8 Bit)</translation>
    </message>
    <message>
        <source>input of the ROI steps</source>
        <translation>Eingabe der ROI-Schritte</translation>
    </message>
    <message>
        <source>pass %1, t_edge = %2, %3 ROIs%4</source>
        <translation>Durchgang %1, t_edge = %2, %3 ROIs%4</translation>
    </message>
    <message>
        <source> (kept)</source>
        <translation> (behalten)</translation>
    </message>
    <message>
        <source>1 edges #%1</source>
        <translation>1 Kanten #%1</translation>
    </message>
    <message>
        <source>2 dilated #%1</source>
        <translation>2 dilatiert #%1</translation>
    </message>
    <message>
        <source>3 filled #%1</source>
        <translation>3 gefüllt #%1</translation>
    </message>
    <message>
        <source>4 selected</source>
        <translation>4 ausgewählt</translation>
    </message>
    <message>
        <source>the kept mask after dropping small ROIs</source>
        <translation>die behaltene Maske nach dem Verwerfen kleiner ROIs</translation>
    </message>
    <message>
        <source>%1 ROIs in false colour%2</source>
        <translation>%1 ROIs in Falschfarben%2</translation>
    </message>
    <message>
        <source> (t_edge did not converge)</source>
        <translation> (t_edge ist nicht konvergiert)</translation>
    </message>
    <message>
        <source>Keypoints</source>
        <translation>Schlüsselpunkte</translation>
    </message>
    <message>
        <source>SURF %1 (all)</source>
        <translation>SURF %1 (alle)</translation>
    </message>
    <message>
        <source>%1 keypoints over f1</source>
        <translation>%1 Schlüsselpunkte auf f1</translation>
    </message>
    <message>
        <source>salient SURF %1</source>
        <translation>saliente SURF %1</translation>
    </message>
    <message>
        <source>%1 rows of m_s^%2 (in L_m%3)</source>
        <translation>%1 Zeilen von m_s^%2 (in L_m%3)</translation>
    </message>
    <message>
        <source>, with depth</source>
        <translation>, mit Tiefe</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <source>flow f1→f2 (pass a)</source>
        <translation>Fluss f1→f2 (Durchgang a)</translation>
    </message>
    <message>
        <source>%1 verified flows of the strongest keypoints</source>
        <translation>%1 verifizierte Flüsse der stärksten Schlüsselpunkte</translation>
    </message>
    <message>
        <source>flow f1→f2 (salient)</source>
        <translation>Fluss f1→f2 (salient)</translation>
    </message>
    <message>
        <source>%1 verified flows of the salient keypoints (H magenta, S yellow, V green)</source>
        <translation>%1 verifizierte Flüsse der salienten Schlüsselpunkte (H magenta, S gelb, V grün)</translation>
    </message>
    <message>
        <source>depth layers (AHC)</source>
        <translation>Tiefenschichten (AHC)</translation>
    </message>
    <message>
        <source>%1 layers, blue far … red near</source>
        <translation>%1 Schichten, blau fern … rot nah</translation>
    </message>
    <message>
        <source>dense flow u (DIS)</source>
        <translation>dichter Fluss u (DIS)</translation>
    </message>
    <message>
        <source>u = x1 − x2 of DIS f1→f2 at every pixel, px</source>
        <translation>u = x1 − x2 des DIS-Flusses f1→f2 an jedem Pixel, px</translation>
    </message>
    <message>
        <source>forward-backward error</source>
        <translation>Vorwärts-Rückwärts-Fehler</translation>
    </message>
    <message>
        <source>|forward + backward| at every pixel, px (shown up to %1); %2 % within %3 px (depth.dense_forward_backward_px), where a keypoint&apos;s depth is trusted</source>
        <translation>|vorwärts + rückwärts| an jedem Pixel, px (dargestellt bis %1); %2 % innerhalb von %3 px (depth.dense_forward_backward_px), wo der Tiefe eines Keypoints vertraut wird</translation>
    </message>
</context>
<context>
    <name>srs::studio::StepperView</name>
    <message>
        <source>— (negative)</source>
        <translation>— (negativ)</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>k. A.</translation>
    </message>
    <message>
        <source>t_%</source>
        <translation>t_%</translation>
    </message>
    <message>
        <source>N_top</source>
        <translation>N_top</translation>
    </message>
    <message>
        <source>D_min</source>
        <translation>D_min</translation>
    </message>
    <message>
        <source>D*_min</source>
        <translation>D*_min</translation>
    </message>
    <message>
        <source>variant</source>
        <translation>Variante</translation>
    </message>
    <message>
        <source>d_ratio</source>
        <translation>d_ratio</translation>
    </message>
    <message>
        <source>N_iter</source>
        <translation>N_iter</translation>
    </message>
    <message>
        <source>run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>only wrong decisions</source>
        <translation>nur Fehlentscheidungen</translation>
    </message>
    <message>
        <source>◀ Previous</source>
        <translation>◀ Zurück</translation>
    </message>
    <message>
        <source>Next ▶</source>
        <translation>Weiter ▶</translation>
    </message>
    <message>
        <source>The variants of sec 7.3 and the ablations: decision-only ones decide again at once, channel variants re-match, no_roi and no_depth_weight re-encode</source>
        <translation>Die Varianten aus Abschn. 7.3 und die Ablationen: reine Entscheidungsvarianten entscheiden sofort neu, Kanalvarianten gleichen neu ab, no_roi und no_depth_weight kodieren neu</translation>
    </message>
    <message>
        <source>d_ratio of the test-reference matching: re-matches every test</source>
        <translation>d_ratio des Test-Referenz-Abgleichs: gleicht jeden Test neu ab</translation>
    </message>
    <message>
        <source>N_iter: runs of every test, run k seeds RANSAC with k (sec 7.2)</source>
        <translation>N_iter: Läufe je Test, Lauf k initialisiert RANSAC mit k (Abschn. 7.2)</translation>
    </message>
    <message>
        <source>The run whose Π_s and decision are shown</source>
        <translation>Der Lauf, dessen Π_s und Entscheidung gezeigt werden</translation>
    </message>
    <message>
        <source>test</source>
        <translation>Test</translation>
    </message>
    <message>
        <source>expect</source>
        <translation>erwartet</translation>
    </message>
    <message>
        <source>decision</source>
        <translation>Entscheidung</translation>
    </message>
    <message>
        <source>matched</source>
        <translation>zugeordnet</translation>
    </message>
    <message>
        <source>G_cand</source>
        <translation>G_cand</translation>
    </message>
    <message>
        <source>D_t</source>
        <translation>D_t</translation>
    </message>
    <message>
        <source>verdict</source>
        <translation>Urteil</translation>
    </message>
    <message>
        <source>File ▸ Open test set… (a recognition manifest)</source>
        <translation>Datei ▸ Testsatz öffnen… (ein Erkennungsmanifest)</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;P_acc&lt;/b&gt; %1 (%2/%3) &amp;nbsp; &lt;b&gt;P_rej&lt;/b&gt; %4 (%5/%6) &amp;nbsp; &lt;b&gt;P_overall&lt;/b&gt; %7 &amp;nbsp; over %n run(s)</source>
        <translation>
            <numerusform>&lt;b&gt;P_acc&lt;/b&gt; %1 (%2/%3) &amp;nbsp; &lt;b&gt;P_rej&lt;/b&gt; %4 (%5/%6) &amp;nbsp; &lt;b&gt;P_overall&lt;/b&gt; %7 &amp;nbsp; über %n Lauf</numerusform>
            <numerusform>&lt;b&gt;P_acc&lt;/b&gt; %1 (%2/%3) &amp;nbsp; &lt;b&gt;P_rej&lt;/b&gt; %4 (%5/%6) &amp;nbsp; &lt;b&gt;P_overall&lt;/b&gt; %7 &amp;nbsp; über %n Läufe</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: open a reference database first</source>
        <translation>%1: zuerst eine Referenzdatenbank öffnen</translation>
    </message>
    <message>
        <source>matching %1 tests × %2 runs against %3 references (d_ratio %4, %5)…</source>
        <translation>gleiche %1 Tests × %2 Läufe gegen %3 Referenzen ab (d_ratio %4, %5)…</translation>
    </message>
    <message>
        <source>encoding (%1) and matching %2 tests × %3 runs…</source>
        <translation>kodiere (%1) und gleiche %2 Tests × %3 Läufe ab…</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>encoding %1</source>
        <translation>kodiere %1</translation>
    </message>
    <message>
        <source>matching %1 (run %2 of %3)</source>
        <translation>gleiche %1 ab (Lauf %2 von %3)</translation>
    </message>
    <message>
        <source>%1 — cancelled</source>
        <translation>%1 — abgebrochen</translation>
    </message>
    <message>
        <source>Test set cancelled</source>
        <translation>Testsatz abgebrochen</translation>
    </message>
    <message>
        <source>Decided %1 tests × %2 runs: P_overall %3</source>
        <translation>%1 Tests × %2 Läufe entschieden: P_overall %3</translation>
    </message>
    <message>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>%1 (%2/%3 runs)</source>
        <translation>%1 (%2/%3 Läufe)</translation>
    </message>
    <message>
        <source>right</source>
        <translation>richtig</translation>
    </message>
    <message>
        <source>wrong</source>
        <translation>falsch</translation>
    </message>
    <message>
        <source>%1 — test %2 of %3: &lt;b&gt;%4&lt;/b&gt;%5</source>
        <translation>%1 — Test %2 von %3: &lt;b&gt;%4&lt;/b&gt;%5</translation>
    </message>
    <message>
        <source>test %1</source>
        <translation>Test %1</translation>
    </message>
    <message>
        <source>Inspect test</source>
        <translation>Test inspizieren</translation>
    </message>
    <message>
        <source>Every stage of the shown test&apos;s encoding in the Inspector</source>
        <translation>Jede Stufe der Kodierung des gezeigten Tests im Inspektor</translation>
    </message>
    <message>
        <source>test %1: %2</source>
        <translation>Test %1: %2</translation>
    </message>
</context>
<context>
    <name>srs::widgets::DecisionPanel</name>
    <message>
        <source>n/a</source>
        <translation>k. A.</translation>
    </message>
    <message>
        <source>Export tables…</source>
        <translation>Tabellen exportieren…</translation>
    </message>
    <message>
        <source>Write Π_s, Δ_s and Ξ_s as pi.csv, delta.csv, xi.csv and all of them with the decision and the parameters as decision.json</source>
        <translation>Π_s, Δ_s und Ξ_s als pi.csv, delta.csv, xi.csv schreiben und alle zusammen mit der Entscheidung und den Parametern als decision.json</translation>
    </message>
    <message>
        <source>Match statistic matrix Π_s (candidate in yellow, Δ_s in blue)</source>
        <translation>Match-Statistikmatrix Π_s (Kandidat gelb, Δ_s blau)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Ξ_s&lt;/b&gt; = %1 &amp;nbsp; &lt;b&gt;t_rank&lt;/b&gt; = %2 &amp;nbsp; &lt;b&gt;D_t&lt;/b&gt; = %3 &amp;nbsp; &lt;b&gt;D_min&lt;/b&gt; = %4 &amp;nbsp; &lt;b&gt;G_cand&lt;/b&gt; = %5%6</source>
        <translation>&lt;b&gt;Ξ_s&lt;/b&gt; = %1 &amp;nbsp; &lt;b&gt;t_rank&lt;/b&gt; = %2 &amp;nbsp; &lt;b&gt;D_t&lt;/b&gt; = %3 &amp;nbsp; &lt;b&gt;D_min&lt;/b&gt; = %4 &amp;nbsp; &lt;b&gt;G_cand&lt;/b&gt; = %5%6</translation>
    </message>
    <message>
        <source> &amp;nbsp; (ambiguous: Δ_s empty)</source>
        <translation> &amp;nbsp; (mehrdeutig: Δ_s leer)</translation>
    </message>
    <message>
        <source>ACCEPT</source>
        <translation>AKZEPTIERT</translation>
    </message>
    <message>
        <source>REJECT</source>
        <translation>ABGELEHNT</translation>
    </message>
    <message>
        <source>No decision to export</source>
        <translation>Keine Entscheidung zum Exportieren</translation>
    </message>
    <message>
        <source>Export Π_s, Δ_s and Ξ_s into</source>
        <translation>Π_s, Δ_s und Ξ_s exportieren nach</translation>
    </message>
    <message>
        <source>Export tables</source>
        <translation>Tabellen exportieren</translation>
    </message>
</context>
<context>
    <name>srs::widgets::FileDialogs</name>
    <message>
        <source>Folder</source>
        <translation>Ordner</translation>
    </message>
    <message>
        <source>srs reference database</source>
        <translation>srs-Referenzdatenbank</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>%1 is a reference database that is open; choose another name.</source>
        <translation>%1 ist eine geöffnete Referenzdatenbank; wählen Sie einen anderen Namen.</translation>
    </message>
</context>
<context>
    <name>srs::widgets::ImageView</name>
    <message>
        <source>no image</source>
        <translation>kein Bild</translation>
    </message>
    <message>
        <source>Save image as PNG…</source>
        <translation>Bild als PNG speichern…</translation>
    </message>
    <message>
        <source>%1 × %2 px — wheel: zoom, drag: pan, double-click: fit</source>
        <translation>%1 × %2 px — Mausrad: Zoom, Ziehen: Verschieben, Doppelklick: Einpassen</translation>
    </message>
    <message>
        <source>Save image as PNG</source>
        <translation>Bild als PNG speichern</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Save image</source>
        <translation>Bild speichern</translation>
    </message>
    <message>
        <source>%1: cannot write the image</source>
        <translation>%1: das Bild kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>value</source>
        <translation>Wert</translation>
    </message>
</context>
<context>
    <name>srs::widgets::MatchStatisticsModel</name>
    <message>
        <source>Δ_s</source>
        <translation>Δ_s</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>k. A.</translation>
    </message>
    <message>
        <source>Candidate match G_cand (eq 6.9)</source>
        <translation>Kandidat G_cand (Gl. 6.9)</translation>
    </message>
    <message>
        <source>Row of the decision matrix Δ_s</source>
        <translation>Zeile der Entscheidungsmatrix Δ_s</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <source>N%</source>
        <translation>N%</translation>
    </message>
</context>
<context>
    <name>srs::widgets::SceneCloudView</name>
    <message>
        <source>this build has no VTK (SRS_WITH_VTK=OFF)</source>
        <translation>dieser Build hat kein VTK (SRS_WITH_VTK=OFF)</translation>
    </message>
    <message>
        <source>no QGuiApplication</source>
        <translation>keine QGuiApplication</translation>
    </message>
    <message>
        <source>the Qt platform &quot;%1&quot; has no OpenGL</source>
        <translation>die Qt-Plattform „%1“ hat kein OpenGL</translation>
    </message>
    <message>
        <source>OpenGL disabled by SRS_DISABLE_GL</source>
        <translation>OpenGL durch SRS_DISABLE_GL abgeschaltet</translation>
    </message>
    <message>
        <source>no OpenGL context could be created</source>
        <translation>es konnte kein OpenGL-Kontext erzeugt werden</translation>
    </message>
    <message>
        <source>the OpenGL context could not be made current</source>
        <translation>der OpenGL-Kontext konnte nicht aktiviert werden</translation>
    </message>
    <message>
        <source>OpenGL %1.%2 is below the 3.2 VTK needs</source>
        <translation>OpenGL %1.%2 liegt unter der 3.2, die VTK braucht</translation>
    </message>
    <message>
        <source>3-D view unavailable: OpenGL is unavailable (%1). Run the studio on an X11 display (or under xvfb-run with QT_QPA_PLATFORM=xcb) to see the Scene matrices in 3-D.</source>
        <translation>3-D-Ansicht nicht verfügbar: OpenGL ist nicht verfügbar (%1). Starten Sie das Studio auf einem X11-Display (oder unter xvfb-run mit QT_QPA_PLATFORM=xcb), um die Szenenmatrizen in 3-D zu sehen.</translation>
    </message>
</context>
<context>
    <name>srs::widgets::SceneLibraryModel</name>
    <message>
        <source>%1
place: %2
frames: %3
%4</source>
        <translation>%1
Ort: %2
Bilder: %3
%4</translation>
    </message>
    <message>
        <source>pair</source>
        <translation>Paar</translation>
    </message>
    <message>
        <source>single frame</source>
        <translation>Einzelbild</translation>
    </message>
    <message>
        <source>name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>place</source>
        <translation>Ort</translation>
    </message>
    <message>
        <source>tags</source>
        <translation>Schlagwörter</translation>
    </message>
    <message>
        <source>N_d</source>
        <translation>N_d</translation>
    </message>
    <message>
        <source>depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>created</source>
        <translation>angelegt</translation>
    </message>
</context>
<context>
    <name>srs::widgets::WhyPanel</name>
    <message>
        <source>test encoding</source>
        <translation>Kodierung des Tests</translation>
    </message>
    <message>
        <source>reference encoding</source>
        <translation>Kodierung der Referenz</translation>
    </message>
    <message>
        <source>matching</source>
        <translation>Zuordnung</translation>
    </message>
    <message>
        <source>decision</source>
        <translation>Entscheidung</translation>
    </message>
    <message>
        <source>info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>cause</source>
        <translation>Ursache</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Schwere</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <source>Finding</source>
        <translation>Befund</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Jetzt</translation>
    </message>
    <message>
        <source>Flips at</source>
        <translation>Kippt bei</translation>
    </message>
    <message>
        <source>Then</source>
        <translation>Dann</translation>
    </message>
    <message>
        <source>&lt;b&gt;Findings&lt;/b&gt; (click one to see its evidence)</source>
        <translation>&lt;b&gt;Befunde&lt;/b&gt; (einen anklicken, um seine Belege zu sehen)</translation>
    </message>
    <message>
        <source>&lt;b&gt;What would flip it&lt;/b&gt; (the same Π_s re-decided; no re-encoding)</source>
        <translation>&lt;b&gt;Was sie kippen würde&lt;/b&gt; (dieselbe Π_s neu entschieden; ohne Neukodierung)</translation>
    </message>
    <message>
        <source>none in range</source>
        <translation>keiner im Bereich</translation>
    </message>
    <message>
        <source>ACCEPT</source>
        <translation>AKZEPTIERT</translation>
    </message>
    <message>
        <source>REJECT</source>
        <translation>ABGELEHNT</translation>
    </message>
    <message>
        <source>&lt;b&gt;Cause:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Ursache:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>No decision shown yet.</source>
        <translation>Noch keine Entscheidung angezeigt.</translation>
    </message>
    <message>
        <source>&lt;b&gt;No single cause:&lt;/b&gt; the findings below say what the decision rests on.</source>
        <translation>&lt;b&gt;Keine einzelne Ursache:&lt;/b&gt; die Befunde unten sagen, worauf die Entscheidung beruht.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Parameters:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Parameter:&lt;/b&gt; %1</translation>
    </message>
</context>
</TS>
